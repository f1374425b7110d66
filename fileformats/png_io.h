#pragma once
// 8-bit RGB PNG files through libpng. Written PNGs carry no time or text chunks, so the bytes
// depend only on the pixels.

#include <string>

#include "fileformats/rgb_image.h"

namespace msd::render {

// Writes path atomically (fileformats/atomic_file.h). Throws RenderError naming path.
void WritePng(const std::string& path, const RgbImage& image);

// Reads any PNG and converts it to 8-bit RGB. Throws RenderError naming path.
RgbImage ReadPng(const std::string& path);

}  // namespace msd::render
