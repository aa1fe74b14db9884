// gl_frame_timer: an independent GL timing of one scene, for `phongdiff bench`'s
// "gl_frame_timer" row (docs/performance.md). It shares nothing with phongdiff's GL
// renderer but the scene loader and the model's GLSL (gl_reference/shaders/phong_model.glsl,
// the one GLSL statement of the formula): its own OSMesa or EGL context (EGL: Mesa's
// software device, surfaceless), buffers and minimal vertex/fragment shaders. One frame =
// clear + draw + glFinish + float glReadPixels.
// Prints {"renderer", "prepare_ms", "frames_ms": [...]} on stdout; --image writes the last
// frame (perf/RawImageFile.hpp, no triangle ids) for bench to compare with the oracle.
//   gl_frame_timer SCENE|default [--shader phong|gouraud] [--terms a,d,s] [--size WxH]
//                  [--backend llvmpipe|softpipe] [--platform osmesa|egl] [--frames N]
//                  [--warmup N] [--max-seconds S] [--image OUT.raw]
// LP_NUM_THREADS is the caller's to set.
#include <glad/gl.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#ifdef PHONGDIFF_HAVE_OSMESA
#include <GL/osmesa.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "phongdiff/perf/RawImageFile.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace {

using namespace phongdiff;
using Clock = std::chrono::steady_clock;

struct Args {
  std::string scene, shader = "phong", terms = "ambient,diffuse,specular", size;
  std::string backend = "llvmpipe";
  std::string platform = PHONGDIFF_DEFAULT_PLATFORM;
  std::string image;
  int frames = 10, warmup = 1;
  double maxSeconds = 20.0;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string w = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(w + ": expected a value");
      return argv[++i];
    };
    if (w == "--shader")
      a.shader = value();
    else if (w == "--terms")
      a.terms = value();
    else if (w == "--size")
      a.size = value();
    else if (w == "--backend")
      a.backend = value();
    else if (w == "--platform")
      a.platform = value();
    else if (w == "--image")
      a.image = value();
    else if (w == "--frames")
      a.frames = std::stoi(value());
    else if (w == "--warmup")
      a.warmup = std::stoi(value());
    else if (w == "--max-seconds")
      a.maxSeconds = std::stod(value());
    else if (a.scene.empty())
      a.scene = w;
    else
      throw std::invalid_argument("unexpected argument '" + w + "'");
  }
  if (a.scene.empty()) throw std::invalid_argument("expected a scene file or 'default'");
  if (a.shader != "phong" && a.shader != "gouraud")
    throw std::invalid_argument("--shader: expected phong or gouraud");
  if (a.platform != "osmesa" && a.platform != "egl")
    throw std::invalid_argument("--platform: expected osmesa or egl");
  return a;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Outputs of both stages: world position, normal and colour (phong) or the lit colour.
const char* kVertex = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 uMVP;
uniform vec3 uEye;
out vec3 vPosition;
out vec3 vNormal;
out vec3 vColor;
void main() {
  gl_Position = uMVP * vec4(aPosition, 1.0);
#ifdef GOURAUD
  vColor = phongShade(aPosition, safeNormalize(aNormal), aColor, uEye);
#else
  vPosition = aPosition;
  vNormal = aNormal;
  vColor = aColor;
#endif
}
)";

const char* kFragment = R"(
in vec3 vPosition;
in vec3 vNormal;
in vec3 vColor;
uniform vec3 uEye;
out vec4 oColor;
void main() {
#ifdef GOURAUD
  oColor = vec4(vColor, 1.0);
#else
  oColor = vec4(phongShade(vPosition, safeNormalize(vNormal), vColor, uEye), 1.0);
#endif
}
)";

GLuint compile(GLenum type, const std::string& source) {
  const GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader: ") + log);
  }
  return s;
}

std::string rendererText() {
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + " / " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

// Made current for the rest of the process.
std::string makeOsmesaContext() {
#ifdef PHONGDIFF_HAVE_OSMESA
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) throw std::runtime_error("OSMesaCreateContextAttribs failed");
  static unsigned char dummy[4];
  if (!OSMesaMakeCurrent(context, dummy, GL_UNSIGNED_BYTE, 1, 1) ||
      gladLoadGL(OSMesaGetProcAddress) == 0)
    throw std::runtime_error("cannot make an OSMesa GL 3.3 core context current");
  return rendererText();
#else
  throw std::runtime_error("built without OSMesa: use --platform egl");
#endif
}

// Mesa's software device, or the surfaceless platform without device enumeration.
EGLDisplay softwareDisplay() {
  const auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const auto queryDevices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  const auto deviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!getDisplay) throw std::runtime_error("no eglGetPlatformDisplayEXT");
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (queryDevices && deviceString && queryDevices(16, devices, &count))
    for (EGLint i = 0; i < count; ++i) {
      const char* e = deviceString(devices[i], EGL_EXTENSIONS);
      if (e && std::string(" ").append(e).append(" ").find(" EGL_MESA_device_software ") !=
                   std::string::npos)
        return getDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    }
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  return getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

std::string makeEglContext() {
  const EGLDisplay display = softwareDisplay();
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor) ||
      !eglBindAPI(EGL_OPENGL_API))
    throw std::runtime_error("cannot initialise an EGL display of Mesa's software renderer");
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  const EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) ||
      gladLoadGL(eglGetProcAddress) == 0)
    throw std::runtime_error("cannot make an EGL GL 3.3 core context current");
  return rendererText();
}

struct Object {
  GLuint vao = 0;
  GLsizei indices = 0;
  scene::PhongTerms<float> terms;
};

int run(const Args& a) {
  scene::Scene s = a.scene == "default" ? scene::defaultScene() : scene::loadScene(a.scene);
  if (!a.size.empty()) {
    int w = 0, h = 0;
    if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2)
      throw std::invalid_argument("--size: expected WxH");
    scene::setImageSize(s, w, h);
  }
  const int width = s.image.width, height = s.image.height;
  setenv("GALLIUM_DRIVER", a.backend.c_str(), 1);
  const std::string renderer = a.platform == "egl" ? makeEglContext() : makeOsmesaContext();
  const auto prepareStart = Clock::now();
  const int lights = std::max<int>(1, static_cast<int>(s.lights.size()));
  const std::string header = "#version 330 core\n#define PHONGDIFF_MAX_LIGHTS " +
                             std::to_string(lights) + "\n" +
                             (a.shader == "gouraud" ? "#define GOURAUD\n" : "");
  const std::string model = readFile(PHONGDIFF_SHADER_DIR "/phong_model.glsl");
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, header + model + kVertex));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, header + model + kFragment));
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) throw std::runtime_error("program did not link");
  glUseProgram(program);

  scene::Terms terms;
  terms.ambient = a.terms.find("ambient") != std::string::npos;
  terms.diffuse = a.terms.find("diffuse") != std::string::npos;
  terms.specular = a.terms.find("specular") != std::string::npos;
  std::vector<Object> objects;
  for (const scene::Object& o : s.objects) {
    std::vector<float> vertices;
    for (std::size_t v = 0; v < o.mesh.positions.size(); ++v) {
      const glm::dvec3 c = o.mesh.colors.empty() ? glm::dvec3(1.0) : o.mesh.colors[v];
      for (const glm::dvec3& x : {o.mesh.positions[v], o.mesh.normals[v], c})
        vertices.insert(vertices.end(), {float(x.x), float(x.y), float(x.z)});
    }
    Object g;
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STATIC_DRAW);
    for (GLuint k = 0; k < 3; ++k) {
      glEnableVertexAttribArray(k);
      glVertexAttribPointer(k, 3, GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                            reinterpret_cast<void*>(k * 3 * sizeof(float)));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(o.mesh.triangles.size() * sizeof(glm::uvec3)),
                 o.mesh.triangles.data(), GL_STATIC_DRAW);
    g.indices = static_cast<GLsizei>(3 * o.mesh.triangles.size());
    g.terms = scene::makePhongTerms<float>(o.material, s, terms);
    objects.push_back(std::move(g));
  }
  // Light block: std140 vec4 position[L], intensity[L], attenuation[L].
  GLuint ubo = 0;
  glGenBuffers(1, &ubo);
  glUniformBlockBinding(program, glGetUniformBlockIndex(program, "PhongLights"), 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo);

  GLuint fbo = 0, colour = 0, depth = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("framebuffer incomplete");
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const glm::mat4 mvp(s.camera.projection() * s.camera.view());
  glUniformMatrix4fv(glGetUniformLocation(program, "uMVP"), 1, GL_FALSE, &mvp[0][0]);
  const glm::vec3 eye(s.camera.eye);
  glUniform3fv(glGetUniformLocation(program, "uEye"), 1, &eye[0]);
  const auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * 4);
  const double prepareMs =
      std::chrono::duration<double, std::milli>(Clock::now() - prepareStart).count();

  const auto frame = [&] {
    glClearColor(float(s.image.background.x), float(s.image.background.y),
                 float(s.image.background.z), 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Object& g : objects) {
      const scene::PhongTerms<float>& t = g.terms;
      glUniform3fv(at("uAmbient"), 1, &t.ambient[0]);
      glUniform3fv(at("uKd"), 1, &t.kd[0]);
      glUniform3fv(at("uKs"), 1, &t.ks[0]);
      glUniform1f(at("uN"), t.n);
      glUniform1i(at("uUseAmbient"), t.useAmbient);
      glUniform1i(at("uUseDiffuse"), t.useDiffuse);
      glUniform1i(at("uUseSpecular"), t.useSpecular);
      glUniform1i(at("uLightCount"), static_cast<GLint>(t.lights.size()));
      std::vector<float> block(static_cast<std::size_t>(12 * lights), 0.0f);
      for (std::size_t i = 0; i < t.lights.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          block[4 * i + c] = t.lights[i].position[c];
          block[4 * (lights + i) + c] = t.lights[i].intensity[c];
          block[4 * (2 * lights + i) + c] = t.lights[i].attenuation[c];
        }
      glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(block.size() * sizeof(float)),
                   block.data(), GL_DYNAMIC_DRAW);
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, g.indices, GL_UNSIGNED_INT, nullptr);
    }
    glFinish();
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  };
  for (int i = 0; i < a.warmup; ++i) frame();
  nlohmann::json ms = nlohmann::json::array();
  const auto start = Clock::now();
  for (int i = 0; i < a.frames; ++i) {
    const auto t0 = Clock::now();
    frame();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (i >= 2 && std::chrono::duration<double>(Clock::now() - start).count() > a.maxSeconds) break;
  }
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("a GL call failed");
  if (!a.image.empty()) {  // GL's rows run bottom-up, an Image's top-down
    core::Image out(width, height);
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
      std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)), row,
                  out.rgba.begin() + static_cast<std::ptrdiff_t>(row * y));
    perf::writeRawImage(a.image, out);
  }
  std::printf("%s\n",
              nlohmann::json{{"renderer", renderer}, {"prepare_ms", prepareMs}, {"frames_ms", ms}}
                  .dump()
                  .c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "gl_frame_timer: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gl_frame_timer: %s\n", e.what());
    return 3;
  }
}
