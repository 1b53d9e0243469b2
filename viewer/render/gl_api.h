// The OpenGL functions the renderer (and the ImGui backend) call, as function
// pointers loaded through the current context's get-proc-address. Why not
// link libGL or libOSMesa's exports directly: one program holds both an
// OSMesa context (snapshots) and a GLX one (the window), and each hands out
// its own entry points; GLEW and epoxy resolve through GLX only, which does
// nothing under OSMesa. The list is small, so it is kept here by hand.
#pragma once

#include <GL/glcorearb.h>

#include <string>

// glcorearb.h here has no pointer types for the GL 1.1 functions.
typedef void(APIENTRYP PFNGLDRAWARRAYSPROC)(GLenum mode, GLint first, GLsizei count);
typedef void(APIENTRYP PFNGLDRAWELEMENTSPROC)(GLenum mode, GLsizei count, GLenum type,
                                              const void* indices);
typedef void(APIENTRYP PFNGLPOLYGONOFFSETPROC)(GLfloat factor, GLfloat units);
typedef void(APIENTRYP PFNGLGENTEXTURESPROC)(GLsizei n, GLuint* textures);
typedef void(APIENTRYP PFNGLDELETETEXTURESPROC)(GLsizei n, const GLuint* textures);
typedef void(APIENTRYP PFNGLBINDTEXTUREPROC)(GLenum target, GLuint texture);

#define HOLO_GL_FUNCTIONS(X)                                       \
  X(PFNGLGETSTRINGPROC, glGetString)                               \
  X(PFNGLGETERRORPROC, glGetError)                                 \
  X(PFNGLGETINTEGERVPROC, glGetIntegerv)                           \
  X(PFNGLVIEWPORTPROC, glViewport)                                 \
  X(PFNGLSCISSORPROC, glScissor)                                   \
  X(PFNGLCLEARCOLORPROC, glClearColor)                             \
  X(PFNGLCLEARPROC, glClear)                                       \
  X(PFNGLENABLEPROC, glEnable)                                     \
  X(PFNGLDISABLEPROC, glDisable)                                   \
  X(PFNGLISENABLEDPROC, glIsEnabled)                               \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc)                               \
  X(PFNGLDEPTHMASKPROC, glDepthMask)                               \
  X(PFNGLBLENDFUNCPROC, glBlendFunc)                               \
  X(PFNGLBLENDFUNCSEPARATEPROC, glBlendFuncSeparate)               \
  X(PFNGLBLENDEQUATIONPROC, glBlendEquation)                       \
  X(PFNGLBLENDEQUATIONSEPARATEPROC, glBlendEquationSeparate)       \
  X(PFNGLPOLYGONMODEPROC, glPolygonMode)                           \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset)                       \
  X(PFNGLLINEWIDTHPROC, glLineWidth)                               \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei)                           \
  X(PFNGLREADPIXELSPROC, glReadPixels)                             \
  X(PFNGLREADBUFFERPROC, glReadBuffer)                             \
  X(PFNGLFINISHPROC, glFinish)                                     \
  X(PFNGLDRAWARRAYSPROC, glDrawArrays)                             \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements)                         \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, glDrawElementsBaseVertex)     \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                             \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                       \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                             \
  X(PFNGLBUFFERDATAPROC, glBufferData)                             \
  X(PFNGLBUFFERSUBDATAPROC, glBufferSubData)                       \
  X(PFNGLGETSTRINGIPROC, glGetStringi)                             \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                   \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)             \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                   \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)   \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)           \
  X(PFNGLVERTEXATTRIB4FPROC, glVertexAttrib4f)                     \
  X(PFNGLCREATESHADERPROC, glCreateShader)                         \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                         \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                       \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                           \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                 \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                         \
  X(PFNGLDETACHSHADERPROC, glDetachShader)                         \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                       \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                         \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                           \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                         \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)               \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                       \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                             \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)             \
  X(PFNGLGETATTRIBLOCATIONPROC, glGetAttribLocation)               \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                               \
  X(PFNGLUNIFORM1FPROC, glUniform1f)                               \
  X(PFNGLUNIFORM3FPROC, glUniform3f)                               \
  X(PFNGLUNIFORM4FPROC, glUniform4f)                               \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)                 \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                   \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)             \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                   \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)   \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)     \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                 \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)           \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                 \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)           \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)                   \
  X(PFNGLGENTEXTURESPROC, glGenTextures)                           \
  X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                     \
  X(PFNGLBINDTEXTUREPROC, glBindTexture)                           \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                       \
  X(PFNGLTEXIMAGE2DPROC, glTexImage2D)                             \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri)                       \
  X(PFNGLBINDSAMPLERPROC, glBindSampler)                           \
  X(PFNGLGETTEXPARAMETERIVPROC, glGetTexParameteriv)

namespace holo::gl {

#define HOLO_GL_DECLARE(type, name) extern type name;
HOLO_GL_FUNCTIONS(HOLO_GL_DECLARE)
#undef HOLO_GL_DECLARE

using GetProc = void* (*)(const char* name);

// Loads every function through `get`; returns the names it could not find
// ("" when all were found). Call with the context current.
std::string load(GetProc get);

}  // namespace holo::gl
