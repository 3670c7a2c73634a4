// The OpenGL 3.3 core entry points the renderer uses, loaded per context through the
// backend's GetProcAddress (OSMesaGetProcAddress or eglGetProcAddress, which with
// EGL_KHR_get_all_proc_addresses returns core functions too). Internal header.
#pragma once

#include <GL/glcorearb.h>

#include <string>

#include "usvsim/render/gl_context.hpp"

namespace usvsim::render {

// X(name-without-gl, PFN type)
#define USVSIM_GL_FUNCTIONS(X)                                               \
  X(GetString, PFNGLGETSTRINGPROC)                                           \
  X(GetError, PFNGLGETERRORPROC)                                             \
  X(GetIntegerv, PFNGLGETINTEGERVPROC)                                       \
  X(Enable, PFNGLENABLEPROC)                                                 \
  X(Disable, PFNGLDISABLEPROC)                                               \
  X(Viewport, PFNGLVIEWPORTPROC)                                             \
  X(Scissor, PFNGLSCISSORPROC)                                               \
  X(CullFace, PFNGLCULLFACEPROC)                                             \
  X(ClearColor, PFNGLCLEARCOLORPROC)                                         \
  X(ClearDepth, PFNGLCLEARDEPTHPROC)                                         \
  X(Clear, PFNGLCLEARPROC)                                                   \
  X(DepthFunc, PFNGLDEPTHFUNCPROC)                                           \
  X(DepthMask, PFNGLDEPTHMASKPROC)                                           \
  X(BlendFunc, PFNGLBLENDFUNCPROC)                                           \
  X(PixelStorei, PFNGLPIXELSTOREIPROC)                                       \
  X(ReadPixels, PFNGLREADPIXELSPROC)                                         \
  X(ReadBuffer, PFNGLREADBUFFERPROC)                                         \
  X(Finish, PFNGLFINISHPROC)                                                 \
  X(Flush, PFNGLFLUSHPROC)                                                   \
  X(MapBufferRange, PFNGLMAPBUFFERRANGEPROC)                                 \
  X(UnmapBuffer, PFNGLUNMAPBUFFERPROC)                                       \
  X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                               \
  X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                         \
  X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                               \
  X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)               \
  X(FramebufferTexture2D, PFNGLFRAMEBUFFERTEXTURE2DPROC)                     \
  X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                 \
  X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                             \
  X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                       \
  X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                             \
  X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)                       \
  X(RenderbufferStorageMultisample, PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC) \
  X(BlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC)                               \
  X(GenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                               \
  X(DeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                         \
  X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)                               \
  X(GenBuffers, PFNGLGENBUFFERSPROC)                                         \
  X(DeleteBuffers, PFNGLDELETEBUFFERSPROC)                                   \
  X(BindBuffer, PFNGLBINDBUFFERPROC)                                         \
  X(BufferData, PFNGLBUFFERDATAPROC)                                         \
  X(BufferSubData, PFNGLBUFFERSUBDATAPROC)                                   \
  X(VertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)                       \
  X(EnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)               \
  X(CreateShader, PFNGLCREATESHADERPROC)                                     \
  X(ShaderSource, PFNGLSHADERSOURCEPROC)                                     \
  X(CompileShader, PFNGLCOMPILESHADERPROC)                                   \
  X(GetShaderiv, PFNGLGETSHADERIVPROC)                                       \
  X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                             \
  X(DeleteShader, PFNGLDELETESHADERPROC)                                     \
  X(CreateProgram, PFNGLCREATEPROGRAMPROC)                                   \
  X(AttachShader, PFNGLATTACHSHADERPROC)                                     \
  X(LinkProgram, PFNGLLINKPROGRAMPROC)                                       \
  X(GetProgramiv, PFNGLGETPROGRAMIVPROC)                                     \
  X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                           \
  X(DeleteProgram, PFNGLDELETEPROGRAMPROC)                                   \
  X(UseProgram, PFNGLUSEPROGRAMPROC)                                         \
  X(GetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                         \
  X(Uniform1i, PFNGLUNIFORM1IPROC)                                           \
  X(Uniform1f, PFNGLUNIFORM1FPROC)                                           \
  X(Uniform2f, PFNGLUNIFORM2FPROC)                                           \
  X(Uniform3f, PFNGLUNIFORM3FPROC)                                           \
  X(Uniform4f, PFNGLUNIFORM4FPROC)                                           \
  X(UniformMatrix3fv, PFNGLUNIFORMMATRIX3FVPROC)                             \
  X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                             \
  X(GenTextures, PFNGLGENTEXTURESPROC)                                       \
  X(DeleteTextures, PFNGLDELETETEXTURESPROC)                                 \
  X(BindTexture, PFNGLBINDTEXTUREPROC)                                       \
  X(ActiveTexture, PFNGLACTIVETEXTUREPROC)                                   \
  X(TexImage2D, PFNGLTEXIMAGE2DPROC)                                         \
  X(TexParameteri, PFNGLTEXPARAMETERIPROC)                                   \
  X(DrawArrays, PFNGLDRAWARRAYSPROC)                                         \
  X(DrawElements, PFNGLDRAWELEMENTSPROC)

struct GlApi {
#define USVSIM_GL_MEMBER(name, type) type name = nullptr;
  USVSIM_GL_FUNCTIONS(USVSIM_GL_MEMBER)
#undef USVSIM_GL_MEMBER

  using Proc = void (*)();
  using Loader = Proc (*)(const char* name);
  // Loads every entry point; returns the name of the first one missing (empty on success).
  std::string load(Loader loader);

  // Throws std::runtime_error("GL error 0x.... in <where>") if glGetError reports one.
  void check(const char* where) const;
};

}  // namespace usvsim::render
