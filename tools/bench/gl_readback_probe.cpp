// gl_readback_probe (README, bench_render row): what a 1280x720 RGBA8 read-back costs on the
// machine's OpenGL (Mesa's llvmpipe here) apart from the rasterisation it waits for, and what
// a read of the frame before waits for: a shaded full-screen triangle into a texture FBO, then
//   1. glFinish, then glReadPixels as GL_RGBA / GL_BGRA x GL_UNSIGNED_BYTE /
//      GL_UNSIGNED_INT_8_8_8_8_REV, into client memory or a pixel buffer object;
//   2. whether glFlush returns before the rasterisation (glFinish after it takes the time);
//   3. frames k into two FBOs in turn, WORK_MS of draw-thread work standing for the binning,
//      frame k - 1 read after frame k's flush and k - 1's fence: synchronous, from the same
//      context, from a second (shared) context, or by a reader thread with that context while
//      the draw thread has not flushed frame k yet.
// Diagnosis tool, not built by CMake. Build and run (EGL surfaceless, as `auto` picks here):
//   c++ -std=c++20 -O2 -pthread tools/bench/gl_readback_probe.cpp -o /tmp/glrb -lEGL -lOpenGL
//   /tmp/glrb
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kW = 1280, kH = 720, kFrames = 40;
constexpr double kWorkMs = 3.0;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
void work(double t_ms) {  // busy, as binning is
  const auto t0 = Clock::now();
  while (ms(t0, Clock::now()) < t_ms) {
  }
}

struct Gl {
  EGLDisplay dpy = EGL_NO_DISPLAY;
  EGLContext main = EGL_NO_CONTEXT, shared = EGL_NO_CONTEXT;
  GLuint tex[2] = {}, fbo[2] = {}, depth[2] = {}, read_fbo[2] = {};  // read_fbo: `shared`'s
  std::vector<unsigned char> buf = std::vector<unsigned char>(4 * kW * kH);
  void current(EGLContext c) const { eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c); }
};

GLuint program() {
  const char* vs =
      "#version 330 core\nvoid main() { vec2 p = vec2((gl_VertexID & 1) * 4 - 1, "
      "(gl_VertexID & 2) * 2 - 1); gl_Position = vec4(p, 0.5, 1.0); }";
  const char* fs =
      "#version 330 core\nout vec4 c; void main() { vec2 q = gl_FragCoord.xy; float s = 0.0; "
      "for (int i = 0; i < 8; ++i) s += sin(q.x * 0.01 * float(i) + q.y * 0.02); "
      "c = vec4(fract(s), fract(q.x / 97.0), fract(q.y / 31.0), 1.0); }";
  const GLuint p = glCreateProgram();
  for (auto [kind, src] : {std::pair<GLenum, const char*>{GL_VERTEX_SHADER, vs},
                           std::pair<GLenum, const char*>{GL_FRAGMENT_SHADER, fs}}) {
    const GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    glAttachShader(p, s);
  }
  glLinkProgram(p);
  return p;
}

void make(Gl& g) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  g.dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (eglInitialize(g.dpy, &major, &minor) != EGL_TRUE || eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
    std::exit((std::puts("EGL surfaceless: no display"), 1));
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  g.main = eglCreateContext(g.dpy, nullptr, EGL_NO_CONTEXT, attribs);
  g.shared = eglCreateContext(g.dpy, nullptr, g.main, attribs);
  if (g.main == EGL_NO_CONTEXT || g.shared == EGL_NO_CONTEXT)
    std::exit((std::puts("EGL: no 3.3 core contexts"), 1));
  g.current(g.main);
  std::printf("%s, %s\n", glGetString(GL_RENDERER), glGetString(GL_VERSION));
  glGenTextures(2, g.tex);
  glGenFramebuffers(2, g.fbo);
  glGenRenderbuffers(2, g.depth);
  for (int i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, g.tex[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kW, kH, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, g.fbo[i]);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.tex[i], 0);
    glBindRenderbuffer(GL_RENDERBUFFER, g.depth[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, kW, kH);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth[i]);
  }
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glUseProgram(program());
  glViewport(0, 0, kW, kH);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glFinish();
  g.current(g.shared);  // FBOs are not shared: the second context's own, on the same textures
  glGenFramebuffers(2, g.read_fbo);
  for (int i = 0; i < 2; ++i) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.read_fbo[i]);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.tex[i], 0);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  g.current(g.main);
}

void draw(const Gl& g, int i) {
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo[i]);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

// 1. The read alone, after glFinish, by format, type and destination.
void formats(Gl& g) {
  GLint f = 0, t = 0;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo[0]);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &f);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE, &t);
  std::printf("GL_IMPLEMENTATION_COLOR_READ_FORMAT/TYPE 0x%x/0x%x\n", f, t);
  GLuint pbo = 0;
  glGenBuffers(1, &pbo);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
  glBufferData(GL_PIXEL_PACK_BUFFER, 4 * kW * kH, nullptr, GL_STREAM_READ);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  const struct {
    const char* name;
    GLenum format, type;
  } cases[] = {{"RGBA/UNSIGNED_BYTE", GL_RGBA, GL_UNSIGNED_BYTE},
               {"BGRA/UNSIGNED_BYTE", GL_BGRA, GL_UNSIGNED_BYTE},
               {"RGBA/8_8_8_8_REV", GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV},
               {"BGRA/8_8_8_8_REV", GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV}};
  for (const auto& c : cases)
    for (const bool into_pbo : {false, true}) {
      std::vector<double> finish, read;
      for (int k = 0; k < 25; ++k) {
        draw(g, 0);
        const auto t0 = Clock::now();
        glFinish();
        const auto t1 = Clock::now();
        glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo[0]);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, into_pbo ? pbo : 0);
        glReadPixels(0, 0, kW, kH, c.format, c.type, into_pbo ? nullptr : g.buf.data());
        if (into_pbo) {
          const void* m = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, 4 * kW * kH, GL_MAP_READ_BIT);
          if (m != nullptr) std::memcpy(g.buf.data(), m, 16);
          glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
        }
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        if (k >= 5) finish.push_back(ms(t0, t1)), read.push_back(ms(t1, Clock::now()));
      }
      std::printf("  %-20s %-6s glFinish %5.2f ms, read %5.2f ms\n", c.name,
                  into_pbo ? "PBO" : "client", median(finish), median(read));
    }
}

// 2. Whether glFlush waits for the rasterisation.
void flush(const Gl& g) {
  std::vector<double> f, fin;
  for (int k = 0; k < 25; ++k) {
    draw(g, 0);
    const auto t0 = Clock::now();
    glFlush();
    const auto t1 = Clock::now();
    glFinish();
    if (k >= 5) f.push_back(ms(t0, t1)), fin.push_back(ms(t1, Clock::now()));
  }
  std::printf("glFlush %.3f ms, then glFinish %.2f ms\n", median(f), median(fin));
}

enum class Mode { sync, fence_same, fence_shared };

// 3a. Frames in turn into the two FBOs; frame k - 1 read after frame k's flush (or frame k
// read at once: Mode::sync).
void in_turn(Gl& g, Mode mode, const char* name) {
  GLsync fence[2] = {nullptr, nullptr};
  std::vector<double> read;
  const auto t0 = Clock::now();
  for (int k = 0; k < kFrames; ++k) {
    const int cur = k & 1, prev = cur ^ 1;
    draw(g, cur);
    work(kWorkMs);
    const auto r0 = Clock::now();
    if (mode == Mode::sync) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo[cur]);
      glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, g.buf.data());
      read.push_back(ms(r0, Clock::now()));
      continue;
    }
    fence[cur] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    if (k == 0) continue;
    const GLenum w = glClientWaitSync(fence[prev], GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000);
    glDeleteSync(fence[prev]);
    const auto r1 = Clock::now();
    if (mode == Mode::fence_shared) g.current(g.shared);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, (mode == Mode::fence_shared ? g.read_fbo : g.fbo)[prev]);
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, g.buf.data());
    if (mode == Mode::fence_shared) g.current(g.main);
    read.push_back(ms(r1, Clock::now()));
    if (k == kFrames - 1)
      std::printf("  (the fence before the read: %s)\n",
                  w == GL_ALREADY_SIGNALED ? "already signalled" : "waited for");
  }
  glFinish();
  std::printf("  %-32s %5.2f ms a frame, read %5.2f ms\n", name, ms(t0, Clock::now()) / kFrames,
              median(read));
}

// 3b. A reader thread with the shared context waits for frame k's fence and reads it while the
// draw thread works on frame k + 1 (not flushed yet).
void reader_thread(Gl& g) {
  std::mutex m;
  std::condition_variable cv;
  int posted = -1, done = -2;
  GLsync fence[2] = {nullptr, nullptr};
  std::vector<double> read;
  g.current(EGL_NO_CONTEXT);
  std::thread reader([&] {
    g.current(g.shared);
    for (int k = 0; k < kFrames; ++k) {
      {
        std::unique_lock lk(m);
        cv.wait(lk, [&] { return posted >= k; });
      }
      glClientWaitSync(fence[k & 1], 0, 1000000000);
      glDeleteSync(fence[k & 1]);
      const auto r0 = Clock::now();
      glBindFramebuffer(GL_READ_FRAMEBUFFER, g.read_fbo[k & 1]);
      glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, g.buf.data());
      read.push_back(ms(r0, Clock::now()));
      {
        std::lock_guard lk(m);
        done = k;
      }
      cv.notify_all();
    }
    g.current(EGL_NO_CONTEXT);
  });
  g.current(g.main);
  const auto t0 = Clock::now();
  for (int k = 0; k < kFrames; ++k) {
    {
      std::unique_lock lk(m);
      cv.wait(lk, [&] { return done >= k - 2; });  // its FBO read back
    }
    draw(g, k & 1);
    work(kWorkMs);
    fence[k & 1] = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    {
      std::lock_guard lk(m);
      posted = k;
    }
    cv.notify_all();
  }
  reader.join();
  std::printf("  %-32s %5.2f ms a frame, read %5.2f ms\n", "reader thread, shared context",
              ms(t0, Clock::now()) / kFrames, median(read));
}

}  // namespace

int main() {
  Gl g;
  make(g);
  formats(g);
  flush(g);
  std::printf("frames in turn, %.1f ms of draw-thread work each:\n", kWorkMs);
  in_turn(g, Mode::sync, "synchronous");
  in_turn(g, Mode::fence_same, "frame before, same context");
  in_turn(g, Mode::fence_shared, "frame before, shared context");
  reader_thread(g);
  return 0;
}
