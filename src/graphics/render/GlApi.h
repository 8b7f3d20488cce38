// The GL entry points the renderer uses, fetched through OSMesaGetProcAddress (internal).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

namespace spacearm::graphics::render::detail {

// X-macro lists: (member name, GL function name, pointer type).
// GL 1.x, whose prototypes gl.h declares: the program does not link libOSMesa (OsMesa.h).
#define SPACEARM_GL_CORE_FUNCTIONS(X)                             \
  X(Clear, glClear, decltype(&::glClear))                         \
  X(ClearColor, glClearColor, decltype(&::glClearColor))          \
  X(ClearDepth, glClearDepth, decltype(&::glClearDepth))          \
  X(ClearStencil, glClearStencil, decltype(&::glClearStencil))    \
  X(ColorMask, glColorMask, decltype(&::glColorMask))             \
  X(CullFace, glCullFace, decltype(&::glCullFace))                \
  X(DepthFunc, glDepthFunc, decltype(&::glDepthFunc))             \
  X(DepthMask, glDepthMask, decltype(&::glDepthMask))             \
  X(Disable, glDisable, decltype(&::glDisable))                   \
  X(DrawArrays, glDrawArrays, decltype(&::glDrawArrays))          \
  X(DrawBuffer, glDrawBuffer, decltype(&::glDrawBuffer))          \
  X(DrawElements, glDrawElements, decltype(&::glDrawElements))    \
  X(Enable, glEnable, decltype(&::glEnable))                      \
  X(FrontFace, glFrontFace, decltype(&::glFrontFace))             \
  X(GetError, glGetError, decltype(&::glGetError))                \
  X(GetIntegerv, glGetIntegerv, decltype(&::glGetIntegerv))       \
  X(GetString, glGetString, decltype(&::glGetString))             \
  X(PixelStorei, glPixelStorei, decltype(&::glPixelStorei))       \
  X(PolygonMode, glPolygonMode, decltype(&::glPolygonMode))       \
  X(PolygonOffset, glPolygonOffset, decltype(&::glPolygonOffset)) \
  X(ReadBuffer, glReadBuffer, decltype(&::glReadBuffer))          \
  X(ReadPixels, glReadPixels, decltype(&::glReadPixels))          \
  X(Scissor, glScissor, decltype(&::glScissor))                   \
  X(StencilFunc, glStencilFunc, decltype(&::glStencilFunc))       \
  X(StencilMask, glStencilMask, decltype(&::glStencilMask))       \
  X(StencilOp, glStencilOp, decltype(&::glStencilOp))             \
  X(Viewport, glViewport, decltype(&::glViewport))

// GL 2.0 to 3.3.
#define SPACEARM_GL_FUNCTIONS(X)                                                          \
  X(GenFramebuffers, glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                         \
  X(DeleteFramebuffers, glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                \
  X(BindFramebuffer, glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                         \
  X(FramebufferRenderbuffer, glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC) \
  X(CheckFramebufferStatus, glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)    \
  X(BlitFramebuffer, glBlitFramebuffer, PFNGLBLITFRAMEBUFFERPROC)                         \
  X(GenRenderbuffers, glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                      \
  X(DeleteRenderbuffers, glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)             \
  X(BindRenderbuffer, glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                      \
  X(RenderbufferStorage, glRenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)             \
  X(RenderbufferStorageMultisample, glRenderbufferStorageMultisample,                     \
    PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC)                                              \
  X(GenVertexArrays, glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                         \
  X(DeleteVertexArrays, glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                \
  X(BindVertexArray, glBindVertexArray, PFNGLBINDVERTEXARRAYPROC)                         \
  X(GenBuffers, glGenBuffers, PFNGLGENBUFFERSPROC)                                        \
  X(DeleteBuffers, glDeleteBuffers, PFNGLDELETEBUFFERSPROC)                               \
  X(BindBuffer, glBindBuffer, PFNGLBINDBUFFERPROC)                                        \
  X(BufferData, glBufferData, PFNGLBUFFERDATAPROC)                                        \
  X(EnableVertexAttribArray, glEnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC) \
  X(VertexAttribPointer, glVertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)             \
  X(CreateShader, glCreateShader, PFNGLCREATESHADERPROC)                                  \
  X(DeleteShader, glDeleteShader, PFNGLDELETESHADERPROC)                                  \
  X(ShaderSource, glShaderSource, PFNGLSHADERSOURCEPROC)                                  \
  X(CompileShader, glCompileShader, PFNGLCOMPILESHADERPROC)                               \
  X(GetShaderiv, glGetShaderiv, PFNGLGETSHADERIVPROC)                                     \
  X(GetShaderInfoLog, glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                      \
  X(CreateProgram, glCreateProgram, PFNGLCREATEPROGRAMPROC)                               \
  X(DeleteProgram, glDeleteProgram, PFNGLDELETEPROGRAMPROC)                               \
  X(AttachShader, glAttachShader, PFNGLATTACHSHADERPROC)                                  \
  X(BindAttribLocation, glBindAttribLocation, PFNGLBINDATTRIBLOCATIONPROC)                \
  X(LinkProgram, glLinkProgram, PFNGLLINKPROGRAMPROC)                                     \
  X(GetProgramiv, glGetProgramiv, PFNGLGETPROGRAMIVPROC)                                  \
  X(GetProgramInfoLog, glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                   \
  X(UseProgram, glUseProgram, PFNGLUSEPROGRAMPROC)                                        \
  X(GetUniformLocation, glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                \
  X(Uniform1i, glUniform1i, PFNGLUNIFORM1IPROC)                                           \
  X(Uniform1f, glUniform1f, PFNGLUNIFORM1FPROC)                                           \
  X(Uniform3f, glUniform3f, PFNGLUNIFORM3FPROC)                                           \
  X(Uniform4f, glUniform4f, PFNGLUNIFORM4FPROC)                                           \
  X(UniformMatrix3fv, glUniformMatrix3fv, PFNGLUNIFORMMATRIX3FVPROC)                      \
  X(UniformMatrix4fv, glUniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                      \
  X(BlendFuncSeparate, glBlendFuncSeparate, PFNGLBLENDFUNCSEPARATEPROC)

// The entry points, loaded once for the current OSMesa context.
struct GlApi {
#define SPACEARM_GL_MEMBER(member, name, type) type member = nullptr;
  SPACEARM_GL_CORE_FUNCTIONS(SPACEARM_GL_MEMBER)
  SPACEARM_GL_FUNCTIONS(SPACEARM_GL_MEMBER)
#undef SPACEARM_GL_MEMBER

  // Fills every pointer; throws RenderError naming the first function OSMesa does not provide.
  void load();
};

// The entry points, loaded once per process (OSMesa's are the same for every context; loading
// them opens the library).
const GlApi& gl();

// The name of a GL error code ("GL_OUT_OF_MEMORY", ...).
const char* glErrorName(GLenum error);

}  // namespace spacearm::graphics::render::detail
