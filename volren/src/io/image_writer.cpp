#include "io/image_writer.h"

#include <png.h>
#include <teem/nrrd.h>
#include <turbojpeg.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "io/output_file.h"
#include "io/nrrd_reader.h"

namespace volren {
namespace {

struct PngLayout {
  int width, height, bits, channels;
};

// The message of the libpng error that ended a write.
struct PngError {
  char text[256] = "unknown libpng error";
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->text, sizeof error->text, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}  // warnings change nothing we write

// Only plain C data lives in this frame, so libpng's longjmp skips no destructor.
bool write_png_stream(std::FILE* file, const PngLayout& layout, png_bytep* rows, PngError* error) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, error, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, layout.width, layout.height, layout.bits,
               layout.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool all_opaque(const Image& img) {
  for (size_t i = 3; i < img.rgba.size(); i += 4)
    if (!(img.rgba[i] >= 1.0f)) return false;
  return true;
}

// Clamped to [0,1] (NaN as 0) and rounded to nearest.
unsigned quantize(float v, unsigned max) {
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return max;
  return static_cast<unsigned>(v * static_cast<float>(max) + 0.5f);
}

// Straight colour channels, then alpha when it is kept.
void straight_pixel(const float* p, int channels, float out[4]) {
  const float a = p[3] > 0.0f ? (p[3] < 1.0f ? p[3] : 1.0f) : 0.0f;
  for (int c = 0; c < 3; ++c) out[c] = channels == 3 ? p[c] : (a > 0.0f ? p[c] / a : 0.0f);
  out[3] = a;
}

// PNG samples, top row first, 16-bit ones big-endian as PNG stores them.
std::vector<png_byte> png_samples(const Image& img, const PngLayout& layout) {
  const unsigned max = layout.bits == 16 ? 65535 : 255;
  const int bytes = layout.bits / 8;
  std::vector<png_byte> out;
  out.reserve(static_cast<size_t>(img.width) * img.height * layout.channels * bytes);
  for (int y = img.height - 1; y >= 0; --y) {
    for (int x = 0; x < img.width; ++x) {
      float straight[4];
      straight_pixel(img.pixel(x, y), layout.channels, straight);
      for (int c = 0; c < layout.channels; ++c) {
        const unsigned q = quantize(straight[c], max);
        if (bytes == 2) out.push_back(static_cast<png_byte>(q >> 8));
        out.push_back(static_cast<png_byte>(q & 0xff));
      }
    }
  }
  return out;
}

void check_image(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<size_t>(img.width) * img.height * 4)
    throw InputError(path, "cannot write an empty or inconsistent image (" +
                               std::to_string(img.width) + "x" + std::to_string(img.height) + ")");
}

// The PNG of an image into `file`; false (and error's text) when libpng fails.
bool write_png_to(std::FILE* file, const Image& img, int bits, PngError* error) {
  const PngLayout layout{img.width, img.height, bits, all_opaque(img) ? 3 : 4};
  std::vector<png_byte> samples = png_samples(img, layout);
  std::vector<png_bytep> rows(static_cast<size_t>(img.height));
  const size_t stride = samples.size() / rows.size();
  for (size_t r = 0; r < rows.size(); ++r) rows[r] = samples.data() + r * stride;
  return write_png_stream(file, layout, rows.data(), error);
}

void check_png_bits(const std::string& where, int bits) {
  if (bits != 8 && bits != 16)
    throw InputError(where, "PNG bit depth must be 8 or 16, not " + std::to_string(bits));
}

}  // namespace

void write_png(const std::string& path, const Image& img, int bits) {
  check_png_bits(path, bits);
  check_image(path, img);
  OutputFile out(path);
  PngError error;
  if (!write_png_to(out.file(), img, bits, &error))
    throw InputError(path, std::string("cannot write PNG: ") + error.text);
  out.commit();
}

std::vector<uint8_t> encode_png(const Image& img, int bits) {
  check_png_bits("PNG encoder", bits);
  check_image("PNG encoder", img);
  // libpng writes to a FILE*; a memory stream lets both writers share it.
  char* data = nullptr;
  size_t size = 0;
  std::FILE* memory = open_memstream(&data, &size);
  if (!memory) throw std::bad_alloc();
  PngError error;
  const bool ok = write_png_to(memory, img, bits, &error);
  std::fclose(memory);
  std::vector<uint8_t> bytes(data, data + (ok ? size : 0));
  std::free(data);
  if (!ok) throw std::runtime_error(std::string("PNG encoder: ") + error.text);
  return bytes;
}

std::vector<uint8_t> encode_jpeg(const Image& img, int quality) {
  check_image("JPEG encoder", img);
  if (quality < 1 || quality > 100)
    throw InputError("JPEG encoder", "quality must be in 1..100, not " + std::to_string(quality));
  const PngLayout rgb8{img.width, img.height, 8, 3};  // JPEG has no alpha: composite a background first
  const std::vector<png_byte> samples = png_samples(img, rgb8);
  tjhandle tj = tjInitCompress();
  if (!tj) throw std::runtime_error("JPEG encoder: cannot start libturbojpeg");
  unsigned char* jpeg = nullptr;
  unsigned long size = 0;
  const int failed = tjCompress2(tj, samples.data(), img.width, 0, img.height, TJPF_RGB, &jpeg, &size,
                                 TJSAMP_420, quality, TJFLAG_FASTDCT);
  const std::string why = failed ? tjGetErrorStr2(tj) : "";
  std::vector<uint8_t> bytes(jpeg, jpeg + (failed ? 0 : size));
  tjFree(jpeg);
  tjDestroy(tj);
  if (failed) throw std::runtime_error("JPEG encoder: " + why);
  return bytes;
}


void write_nrrd_float(const std::string& path, const Image& img) {
  check_image(path, img);
  const size_t row = static_cast<size_t>(img.width) * 4;
  std::vector<float> flipped(img.rgba.size());
  for (int y = 0; y < img.height; ++y)
    std::memcpy(&flipped[(img.height - 1 - y) * row], img.pixel(0, y), row * sizeof(float));

  // nrrdSave ignores failed writes and fclose (a full disk passes), so the
  // file is ours: Teem writes into it, and we check what the OS says.
  OutputFile out(path);
  Nrrd* nrrd = nrrdNew();
  NrrdIoState* nio = nrrdIoStateNew();
  nio->encoding = nrrdEncodingRaw;
  nio->format = nrrdFormatNRRD;  // else Teem picks the format from the file name
  int failed = nrrdWrap_va(nrrd, flipped.data(), nrrdTypeFloat, 3, size_t{4},
                           static_cast<size_t>(img.width), static_cast<size_t>(img.height));
  if (!failed) {
    nrrd->axis[0].kind = nrrdKindRGBAColor;
    nrrdCommentAdd(nrrd, "premultiplied RGBA; the first row is the top of the image");
  }
  if (!failed) failed = nrrdWrite(out.file(), nrrd, nio);
  nrrdIoStateNix(nio);
  nrrdNix(nrrd);  // the data belongs to `flipped`
  if (failed) throw InputError(path, "cannot write NRRD: " + take_nrrd_error());
  out.commit();
}

}  // namespace volren
