#pragma once
// PNG files for Image (through libpng; it stays out of this header).

#include <string>

#include "sim/render/image.h"

namespace asr::sim {

// Writes an 8-bit RGBA PNG through writeFileAtomically (a temporary file in the same folder,
// then a rename), so no half-written PNG is ever left. Throws std::runtime_error naming `path`.
void writePng(const Image& image, const std::string& path);

// Reads a PNG (grey, RGB or RGBA, 8 bit) as RGBA; missing alpha becomes 255. Throws
// std::runtime_error naming `path` if the file is missing, unreadable or not 8 bit.
Image readPng(const std::string& path);

}  // namespace asr::sim
