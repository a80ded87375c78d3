#pragma once
// An 8-bit RGB image in memory: what the renderer produces and the video writer and PNG
// encoder consume. Rows run top to bottom (the usual image order, not OpenGL's).
#include <cstddef>
#include <vector>

namespace hongsim::render {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;  // width * height * 3 bytes, row-major, top row first

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 3) {}
  unsigned char* at(int x, int y) { return pixels.data() + (std::size_t(y) * width + x) * 3; }
  const unsigned char* at(int x, int y) const {
    return pixels.data() + (std::size_t(y) * width + x) * 3;
  }
};

}  // namespace hongsim::render
