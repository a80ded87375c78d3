#pragma once
// PNG files of RgbImage (libpng). Writing is atomic (io/atomic_file.h): a reader sees the
// old file or the complete new one, never a partial PNG.
#include <filesystem>

#include "render/image.h"

namespace hongsim::render {

// Throws std::runtime_error "PATH: ..." if the image cannot be encoded or written.
void write_png(const std::filesystem::path& path, const RgbImage& image);

// Reads an 8-bit RGB or RGBA PNG (alpha dropped); throws std::runtime_error otherwise.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace hongsim::render
