#include "png_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

namespace sepia {
namespace {

// Closes a file left open by an error path; the normal path closes it itself, so that
// the close's result (where a buffered write to a full disk first fails) is checked.
struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;

std::string errno_text(int err) { return err ? std::string(": ") + std::strerror(err) : ""; }

// libpng's default handlers print to stderr; these keep its message for the one error
// line the caller reports.
void on_png_error(png_structp png, png_const_charp msg) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = msg;
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

void write_png(const std::string& path, int w, int h, int color_type, int channels,
               const std::vector<unsigned char>& bytes) {
  FilePtr f(std::fopen(path.c_str(), "wb"));
  if (!f) throw std::runtime_error("cannot open '" + path + "' for writing" + errno_text(errno));
  std::string png_msg;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &png_msg, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: out of memory writing '" + path + "'");
  }
  errno = 0;
  if (setjmp(png_jmpbuf(png))) {
    const int err = errno;
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("error writing '" + path + "'" +
                             (err ? errno_text(err) : ": libpng: " + png_msg));
  }
  png_init_io(png, f.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < h; ++y) {
    png_write_row(png, bytes.data() + static_cast<size_t>(y) * w * channels);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  // stdio buffers the last bytes, so a full disk may show only here: at the flush that
  // fclose does, or as the stream's error flag from an earlier write.
  errno = 0;
  const bool stream_error = std::ferror(f.get()) != 0;
  const bool close_error = std::fclose(f.release()) != 0;
  if (stream_error || close_error)
    throw std::runtime_error("error writing '" + path + "'" + errno_text(errno));
}

}  // namespace

void write_png_over_black(const ImageRgba8& img, const std::string& path) {
  std::vector<unsigned char> bytes(static_cast<size_t>(img.width) * img.height * 3);
  for (size_t i = 0; i < img.px.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      bytes[i * 3 + c] = static_cast<unsigned char>(channel8(img.px[i], c));
  }
  write_png(path, img.width, img.height, PNG_COLOR_TYPE_RGB, 3, bytes);
}

}  // namespace sepia
