// Read-back: RGB and depth (synchronous), and the pipelined read-back for video through two
// pixel buffer objects, as GL's RGBA rows or as YUV 4:2:0 converted by a shader pass.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "renderer_impl.hpp"

namespace usvsim::render {

void Renderer::Impl::unmap() {
  if (pbo_mapped < 0) return;
  gl->BindBuffer(GL_PIXEL_PACK_BUFFER, pbo[pbo_mapped]);
  gl->UnmapBuffer(GL_PIXEL_PACK_BUFFER);
  gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  pbo_mapped = -1;
}

const std::uint8_t* Renderer::Impl::map(int i) {
  const std::size_t bytes = pbo_yuv ? yuv_bytes() : rgba_bytes();
  gl->BindBuffer(GL_PIXEL_PACK_BUFFER, pbo[i]);
  const void* p =
      gl->MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_READ_BIT);
  gl->BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl->check("Renderer: mapping the read-back buffer");
  if (p == nullptr) throw std::runtime_error("Renderer: glMapBufferRange returned no memory");
  pbo_mapped = i;
  return static_cast<const std::uint8_t*>(p);
}

// The colour buffer (resolved) to YUV 4:2:0 in fbo_yuv, a w/4 x 3h/2 RGBA8 target whose bytes,
// read back row by row, are the three planes of ffmpeg's yuv420p one after the other (the
// shader kYuvFs says how).
void Renderer::Impl::draw_yuv() {
  const GlApi& g = *gl;
  const int tw = w / 4, th = 3 * h / 2;
  if (fbo_yuv == 0) {
    g.GenFramebuffers(1, &fbo_yuv);
    g.GenTextures(1, &tex_yuv);
    g.BindTexture(GL_TEXTURE_2D, tex_yuv);
    g.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo_yuv);
    g.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex_yuv, 0);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("Renderer: the YUV framebuffer is incomplete");
  }
  g.BindFramebuffer(GL_FRAMEBUFFER, fbo_yuv);
  g.Viewport(0, 0, tw, th);
  g.Disable(GL_DEPTH_TEST);
  g.Disable(GL_BLEND);
  g.UseProgram(yuv.id);
  g.ActiveTexture(GL_TEXTURE0);
  g.BindTexture(GL_TEXTURE_2D, tex_colour);
  g.Uniform1i(yuv.source, 0);
  g.Uniform2f(yuv.size, static_cast<float>(w), static_cast<float>(h));
  g.BindVertexArray(empty_vao);
  g.DrawArrays(GL_TRIANGLES, 0, 3);
  g.BindVertexArray(0);
  g.Viewport(0, 0, w, h);
  g.check("Renderer: YUV pass");
}

const std::uint8_t* Renderer::Impl::read_pipelined(bool want_yuv) {
  const GlApi& g = *gl;
  unmap();
  resolve();
  if (want_yuv && !yuv_supported())
    throw std::invalid_argument(
        "Renderer: YUV 4:2:0 read-back needs a width divisible by 8 and "
        "a height divisible by 4");
  if (pbo[0] == 0 || want_yuv != pbo_yuv) {  // (re)size the buffers; a pending frame is dropped
    if (pbo[0] == 0) g.GenBuffers(2, pbo);
    pbo_yuv = want_yuv;
    pbo_pending = false;
    for (const GLuint b : pbo) {
      g.BindBuffer(GL_PIXEL_PACK_BUFFER, b);
      g.BufferData(GL_PIXEL_PACK_BUFFER,
                   static_cast<GLsizeiptr>(want_yuv ? yuv_bytes() : rgba_bytes()), nullptr,
                   GL_STREAM_READ);
    }
  }
  if (want_yuv) draw_yuv();
  g.BindFramebuffer(GL_READ_FRAMEBUFFER, want_yuv ? fbo_yuv : fbo);
  g.ReadBuffer(GL_COLOR_ATTACHMENT0);
  g.PixelStorei(GL_PACK_ALIGNMENT, 4);
  g.BindBuffer(GL_PIXEL_PACK_BUFFER, pbo[pbo_next]);
  if (want_yuv)
    g.ReadPixels(0, 0, w / 4, 3 * h / 2, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // into the buffer
  else
    g.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  g.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  g.Flush();  // start the frame's rasterisation now
  g.check("Renderer: pipelined read-back");
  pbo_next ^= 1;  // now the one with the frame before, read into again next time
  const bool previous = pbo_pending;
  pbo_pending = true;
  return previous ? map(pbo_next) : nullptr;
}

const std::uint8_t* Renderer::Impl::drain(bool want_yuv) {
  unmap();
  if (!pbo_pending || want_yuv != pbo_yuv) return nullptr;
  pbo_pending = false;
  return map(pbo_next ^ 1);  // the last one read into
}

const RgbImage& Renderer::read_rgb() {
  Impl& d = *impl_;
  const GlApi& gl = *d.gl;
  d.unmap();
  d.resolve();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, d.w, d.h, GL_RGBA, GL_UNSIGNED_BYTE, d.rgba.data());
  gl.check("Renderer::read_rgb");
  const auto w = static_cast<std::size_t>(d.w), h = static_cast<std::size_t>(d.h);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = d.rgba.data() + 4 * w * (h - 1 - y);  // GL rows start at the bottom
    std::uint8_t* dst = d.rgb.data.data() + 3 * w * y;
    for (std::size_t x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return d.rgb;
}

std::vector<float> Renderer::read_depth() {
  Impl& d = *impl_;
  const GlApi& gl = *d.gl;
  d.unmap();
  d.resolve();
  const auto w = static_cast<std::size_t>(d.w), h = static_cast<std::size_t>(d.h);
  std::vector<float> raw(w * h), out(w * h);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.fbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, d.w, d.h, GL_DEPTH_COMPONENT, GL_FLOAT, raw.data());
  gl.check("Renderer::read_depth");
  for (std::size_t y = 0; y < h; ++y)
    std::copy_n(raw.data() + w * (h - 1 - y), w, out.data() + w * y);
  return out;
}

void Renderer::read_rgba_into(std::uint8_t* dst, std::size_t bytes) {
  Impl& d = *impl_;
  const GlApi& gl = *d.gl;
  if (bytes != d.rgba_bytes())
    throw std::invalid_argument("Renderer::read_rgba_into: " + std::to_string(bytes) +
                                " bytes, the frame has " + std::to_string(d.rgba_bytes()));
  d.unmap();
  d.resolve();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, d.w, d.h, GL_RGBA, GL_UNSIGNED_BYTE, dst);  // Mesa: a memcpy per row
  gl.check("Renderer::read_rgba_into");
}

bool Renderer::reads_wait_for_frame() const {
  const GLubyte* s = impl_->gl->GetString(GL_RENDERER);
  const std::string r = s != nullptr ? reinterpret_cast<const char*>(s) : "";
  return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos;
}

const std::uint8_t* Renderer::read_rgba_pipelined() { return impl_->read_pipelined(false); }
const std::uint8_t* Renderer::read_rgba_drain() { return impl_->drain(false); }
std::size_t Renderer::rgba_bytes() const { return impl_->rgba_bytes(); }

const std::uint8_t* Renderer::read_yuv420p_pipelined() { return impl_->read_pipelined(true); }
const std::uint8_t* Renderer::read_yuv420p_drain() { return impl_->drain(true); }
std::size_t Renderer::yuv420p_bytes() const { return impl_->yuv_bytes(); }
bool Renderer::yuv420p_supported() const { return impl_->yuv_supported(); }

}  // namespace usvsim::render
