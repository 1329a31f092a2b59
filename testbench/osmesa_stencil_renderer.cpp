#include "testbench/osmesa_stencil_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <stdexcept>

namespace hsvsim::testbench {

struct OsmesaStencilRenderer::State {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window = std::vector<unsigned char>(4 * 8 * 8);
  GLuint program = 0, vao = 0, vbo = 0, fbo = 0, color = 0, depth_stencil = 0;
  std::uint32_t width = 0, height = 0;
};

namespace {

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) throw std::runtime_error("OSMesa: shader does not compile");
  return s;
}

void draw(const std::vector<golden::ClipTriangle>& tris) {
  if (tris.empty()) return;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(tris.size() * sizeof(golden::ClipTriangle)),
               tris.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tris.size() * 3));
}

}  // namespace

OsmesaStencilRenderer::OsmesaStencilRenderer() : state_(std::make_unique<State>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  state_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!state_->context) throw std::runtime_error("OSMesa: cannot create a GL 3.3 core context");
  if (!OSMesaMakeCurrent(state_->context, state_->window.data(), GL_UNSIGNED_BYTE, 8, 8)) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  const GLuint vs = compile(GL_VERTEX_SHADER,
                            "#version 330 core\nlayout(location = 0) in vec4 p;\n"
                            "void main() { gl_Position = p; }\n");
  const GLuint fs = compile(GL_FRAGMENT_SHADER,
                            "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  state_->program = glCreateProgram();
  glAttachShader(state_->program, vs);
  glAttachShader(state_->program, fs);
  glLinkProgram(state_->program);
  glUseProgram(state_->program);
  glGenVertexArrays(1, &state_->vao);
  glBindVertexArray(state_->vao);
  glGenBuffers(1, &state_->vbo);
  glBindBuffer(GL_ARRAY_BUFFER, state_->vbo);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glGenFramebuffers(1, &state_->fbo);
  glGenRenderbuffers(1, &state_->color);
  glGenRenderbuffers(1, &state_->depth_stencil);
}

OsmesaStencilRenderer::~OsmesaStencilRenderer() {
  if (state_->context) OSMesaDestroyContext(state_->context);
}

std::string OsmesaStencilRenderer::rendererName() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

GlFrameResult OsmesaStencilRenderer::render(const golden::Frame& frame) {
  State& s = *state_;
  const GLsizei w = static_cast<GLsizei>(frame.width), h = static_cast<GLsizei>(frame.height);
  if (s.width != frame.width || s.height != frame.height) {
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, s.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.color);
    glBindRenderbuffer(GL_RENDERBUFFER, s.depth_stencil);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH32F_STENCIL8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              s.depth_stencil);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("OSMesa: incomplete framebuffer object");
    }
    s.width = frame.width;
    s.height = frame.height;
  }
  glViewport(0, 0, w, h);
  glDepthRange(0.0, 1.0);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glClearDepth(1.0);
  glClearStencil(0);
  glDepthMask(GL_TRUE);
  glStencilMask(0xff);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // Depth pre-pass.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_STENCIL_TEST);
  draw(frame.occluders);

  // Shadow pass: two-sided stencil, no depth writes (docs/golden.md).
  glDepthMask(GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  for (const golden::ShadowVolume& v : frame.volumes) {
    if (v.method == golden::StencilMethod::ZFail) {
      glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
      glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
    } else {
      glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
      glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    }
    draw(v.triangles);
  }

  GlFrameResult r;
  r.stencil.resize(std::size_t{frame.width} * frame.height);
  r.depth.resize(r.stencil.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r.stencil.data());
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, r.depth.data());
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OSMesa: GL error while rendering");
  return r;
}

}  // namespace hsvsim::testbench
