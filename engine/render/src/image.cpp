// Minimal PNG codec (PNG specification, 2nd ed., W3C 2003): signature, IHDR, IDAT (zlib
// stream of filtered scanlines), IEND, each chunk with a CRC-32 over its type and data.
#include "usvsim/render/image.hpp"

#include <zlib.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace usvsim::render {

RgbImage::RgbImage(int w, int h)
    : width(w),
      height(h),
      data(3 * static_cast<std::size_t>(w > 0 ? w : 0) * static_cast<std::size_t>(h > 0 ? h : 0)) {}

namespace {

constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}

void put_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data,
               std::size_t n) {
  put_u32(out, static_cast<std::uint32_t>(n));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (n > 0) out.insert(out.end(), data, data + n);
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(n + 4));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

[[noreturn]] void fail(const std::filesystem::path& f, const std::string& what) {
  throw std::runtime_error(f.string() + ": " + what);
}

int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

void write_png(const std::filesystem::path& file, const RgbImage& img, int level) {
  if (img.width <= 0 || img.height <= 0 ||
      img.data.size() !=
          3 * static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height))
    fail(file, "cannot write an empty or inconsistent image");
  const std::size_t w = static_cast<std::size_t>(img.width);
  const std::size_t h = static_cast<std::size_t>(img.height);
  const std::size_t stride = 3 * w;
  // Filter type 2 (Up) on every row but the first: cheap and good for smooth renders.
  std::vector<std::uint8_t> raw((stride + 1) * h);
  for (std::size_t y = 0; y < h; ++y) {
    std::uint8_t* row = raw.data() + y * (stride + 1);
    const std::uint8_t* src = img.data.data() + y * stride;
    if (y == 0) {
      row[0] = 0;
      std::memcpy(row + 1, src, stride);
    } else {
      row[0] = 2;
      const std::uint8_t* up = src - stride;
      for (std::size_t i = 0; i < stride; ++i)
        row[1 + i] = static_cast<std::uint8_t>(src[i] - up[i]);
    }
  }
  uLongf zlen = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> z(zlen);
  if (compress2(z.data(), &zlen, raw.data(), static_cast<uLong>(raw.size()),
                level < 0 ? 0 : (level > 9 ? 9 : level)) != Z_OK)
    fail(file, "zlib compression failed");

  std::vector<std::uint8_t> out(kSignature.begin(), kSignature.end());
  std::vector<std::uint8_t> ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(w));
  put_u32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bit, truecolour, deflate, filter 0, no interlace
  put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
  put_chunk(out, "IDAT", z.data(), zlen);
  put_chunk(out, "IEND", nullptr, 0);

  std::ofstream os(file, std::ios::binary);
  if (!os) fail(file, "cannot open for writing");
  os.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
  os.close();  // the last block reaches the file only here
  if (!os) fail(file, "write failed");
}

namespace {

// One byte through PNG's row filter `filter` (x the filtered byte; a, b, c its left, upper
// and upper-left neighbours, already unfiltered); -1 for an unknown filter.
int unfilter(int filter, int x, int a, int b, int c) {
  switch (filter) {
    case 0:
      return x;
    case 1:
      return (x + a) & 0xff;
    case 2:
      return (x + b) & 0xff;
    case 3:
      return (x + (a + b) / 2) & 0xff;
    case 4:
      return (x + paeth(a, b, c)) & 0xff;
    default:
      return -1;
  }
}

}  // namespace

RgbImage read_png(const std::filesystem::path& file) {
  std::ifstream is(file, std::ios::binary);
  if (!is) fail(file, "cannot open");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(is)),
                                        std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature.data(), 8) != 0)
    fail(file, "not a PNG file (bad signature)");
  std::size_t pos = 8;
  std::uint32_t w = 0, h = 0;
  int channels = 0;
  bool have_header = false, have_end = false;
  std::vector<std::uint8_t> idat;
  while (pos + 12 <= bytes.size() && !have_end) {
    const std::uint32_t n = get_u32(&bytes[pos]);
    if (n > bytes.size() - pos - 12) fail(file, "truncated chunk at byte " + std::to_string(pos));
    const std::uint8_t* type = &bytes[pos + 4];
    const std::uint8_t* data = type + 4;
    const uLong crc = crc32(0L, type, static_cast<uInt>(n + 4));
    if (crc != get_u32(data + n))
      fail(file, "CRC mismatch in chunk at byte " + std::to_string(pos));
    const std::string t(reinterpret_cast<const char*>(type), 4);
    if (t == "IHDR") {
      if (n != 13) fail(file, "bad IHDR length");
      w = get_u32(data);
      h = get_u32(data + 4);
      const int depth = data[8], colour = data[9], interlace = data[12];
      if (depth != 8)
        fail(file, "only 8-bit PNGs are supported (bit depth " + std::to_string(depth) + ")");
      if (colour == 2)
        channels = 3;
      else if (colour == 6)
        channels = 4;
      else if (colour == 0)
        channels = 1;
      else
        fail(file, "unsupported colour type " + std::to_string(colour));
      if (interlace != 0) fail(file, "interlaced PNGs are not supported");
      if (w == 0 || h == 0 || w > 65536 || h > 65536) fail(file, "unsupported size");
      have_header = true;
    } else if (t == "IDAT") {
      idat.insert(idat.end(), data, data + n);
    } else if (t == "IEND") {
      have_end = true;
    }
    pos += 12 + n;
  }
  if (!have_header) fail(file, "no IHDR chunk");
  if (!have_end) fail(file, "no IEND chunk (truncated file?)");
  const std::size_t bpp = static_cast<std::size_t>(channels);
  const std::size_t stride = bpp * w;
  std::vector<std::uint8_t> raw((stride + 1) * h);
  uLongf rawlen = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &rawlen, idat.data(), static_cast<uLong>(idat.size())) != Z_OK ||
      rawlen != raw.size())
    fail(file, "corrupt or short image data (zlib)");

  std::vector<std::uint8_t> cur(stride), prev(stride, 0);
  RgbImage img(static_cast<int>(w), static_cast<int>(h));
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* row = raw.data() + y * (stride + 1);
    const int filter = row[0];
    for (std::size_t i = 0; i < stride; ++i) {
      const int x = row[1 + i];
      const int a = i >= bpp ? cur[i - bpp] : 0;
      const int b = prev[i];
      const int c = i >= bpp ? prev[i - bpp] : 0;
      const int v = unfilter(filter, x, a, b, c);
      if (v < 0)
        fail(file, "bad filter type " + std::to_string(filter) + " in row " + std::to_string(y));
      cur[i] = static_cast<std::uint8_t>(v);
    }
    std::uint8_t* dst = img.data.data() + y * 3 * w;
    for (std::size_t x = 0; x < w; ++x) {
      for (std::size_t k = 0; k < 3; ++k) dst[3 * x + k] = cur[x * bpp + (channels == 1 ? 0 : k)];
    }
    std::swap(cur, prev);
  }
  return img;
}

}  // namespace usvsim::render
