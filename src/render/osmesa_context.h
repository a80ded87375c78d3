#pragma once
// An OSMesa (Mesa's off-screen, software-rasterised OpenGL: llvmpipe) context: rendering
// without a display, X server or GPU. MuJoCo's mjr_* renderer draws into its own off-screen
// framebuffer (mjFB_OFFSCREEN), so the context's default framebuffer is only a token buffer.
//
// OpenGL contexts are current per thread: create, use and destroy one on the same thread.
namespace hongsim::render {

class OsmesaContext {
 public:
  // Creates an RGBA context with 24-bit depth and 8-bit stencil buffers
  // (OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, NULL)) and makes it current.
  // Throws std::runtime_error with a one-line reason if hongsim was built without OSMesa or
  // the context cannot be created.
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes this context current on the calling thread (cheap if it already is).
  void make_current();

  // Renderer string of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const char* renderer() const;

  // True if this build links OSMesa.
  static bool available();

 private:
  void* context_ = nullptr;                 // OSMesaContext
  unsigned char token_buffer_[4 * 4 * 4];   // 4x4 RGBA default framebuffer (unused for drawing)
};

}  // namespace hongsim::render
