#include "fileformats/png_io.h"

#include <png.h>
#include <unistd.h>

#include <csetjmp>
#include <cstdio>
#include <vector>

#include "fileformats/atomic_file.h"
#include "fileformats/input_file.h"
#include "fileformats/render_error.h"

namespace msd::render {

namespace {

// libpng reports errors by longjmp: these functions keep only trivially destructible locals
// between setjmp and the libpng calls, and return false on error.

bool EncodeRgb(std::FILE* file, int width, int height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_compression_level(png, 9);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
};

// The buffers belong to the caller, so a longjmp skips no destructor.
bool DecodeRgb(std::FILE* file, std::vector<unsigned char>* pixels, std::vector<png_bytep>* rows,
               PngHeader* header) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  // Any bit depth and colour type to 8-bit RGB.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  if (png_get_rowbytes(png, info) != header->width * 3) png_error(png, "unexpected row size");
  pixels->resize(static_cast<std::size_t>(header->width) * header->height * 3);
  rows->resize(header->height);
  for (png_uint_32 y = 0; y < header->height; ++y) {
    (*rows)[y] = pixels->data() + static_cast<std::size_t>(y) * header->width * 3;
  }
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void WritePng(const std::string& path, const RgbImage& image) {
  std::vector<png_bytep> rows(image.height());
  for (int y = 0; y < image.height(); ++y) {
    rows[y] = const_cast<png_bytep>(image.data() + static_cast<std::size_t>(y) * image.width() * 3);
  }
  OutputTarget target(path);
  std::FILE* file = std::fopen(target.writePath().c_str(), "wb");
  if (file == nullptr) throw RenderError(path, "cannot create PNG file");
  const bool encoded = EncodeRgb(file, image.width(), image.height(), rows.data());
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !closed) throw RenderError(path, "PNG write failed");
  target.Commit();
}

RgbImage ReadPng(const std::string& path) {
  std::string why;
  const int fd = OpenInputFile(path, kMaxPngFileBytes, why);  // no FIFO, device or directory
  if (fd < 0 && why.starts_with("cannot open")) throw RenderError(path, "cannot open PNG file");
  if (fd < 0) throw RenderError(path, "PNG file " + why);
  std::FILE* file = fdopen(fd, "rb");
  if (file == nullptr) {
    close(fd);
    throw RenderError(path, "cannot open PNG file");
  }
  std::vector<unsigned char> pixels;
  std::vector<png_bytep> rows;
  PngHeader header;
  const bool decoded = DecodeRgb(file, &pixels, &rows, &header);
  std::fclose(file);
  if (!decoded) throw RenderError(path, "not a readable PNG file");
  RgbImage image(static_cast<int>(header.width), static_cast<int>(header.height), Rgb{});
  for (png_uint_32 y = 0; y < header.height; ++y) {
    for (png_uint_32 x = 0; x < header.width; ++x) {
      const unsigned char* p = &pixels[(static_cast<std::size_t>(y) * header.width + x) * 3];
      image.Set(static_cast<int>(x), static_cast<int>(y), Rgb{p[0], p[1], p[2]});
    }
  }
  return image;
}

}  // namespace msd::render
