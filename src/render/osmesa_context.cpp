#include "render/osmesa_context.h"

#include <stdexcept>
#include <string>

#if HONGSIM_HAVE_OSMESA
#include <GL/osmesa.h>
#endif

namespace hongsim::render {

#if HONGSIM_HAVE_OSMESA

OsmesaContext::OsmesaContext() {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!ctx) {
    throw std::runtime_error("render: OSMesaCreateContextExt failed: no off-screen OpenGL "
                             "(is Mesa's libosmesa6 with llvmpipe installed?)");
  }
  context_ = ctx;
  make_current();
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::make_current() {
  auto* ctx = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, token_buffer_, GL_UNSIGNED_BYTE, 4, 4))
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
}

const char* OsmesaContext::renderer() const {
  const_cast<OsmesaContext*>(this)->make_current();
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

bool OsmesaContext::available() { return true; }

#else  // built without OSMesa

OsmesaContext::OsmesaContext() {
  throw std::runtime_error("render: this hongsim was built without OSMesa (install libosmesa6-dev "
                           "and re-run cmake)");
}
OsmesaContext::~OsmesaContext() = default;
void OsmesaContext::make_current() {}
const char* OsmesaContext::renderer() const { return "none"; }
bool OsmesaContext::available() { return false; }

#endif

}  // namespace hongsim::render
