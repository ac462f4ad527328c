// Fixed-function OpenGL on OSMesa: a lit, tessellated sphere, boxes and a checkered
// floor. Geometry lives in display lists built once, so a frame is a handful of calls.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "camera_geometry.hpp"

namespace klopfdog::sim {
using namespace detail;

namespace {

constexpr int kSphereStacks = 12;
constexpr int kSphereSlices = 18;
constexpr double kFloorHalfSize =
    kFarClip * 0.7;  // the floor reaches the far clip in every direction the camera looks
constexpr SceneColour kRoomBackground{0.72f, 0.71f,
                                      0.69f};  // the room beyond the floor: walls, without chroma
// Room light: a diffuse ceiling light slightly in front and to the side, and ambient
// bounce light strong enough that the ball's underside keeps its colour.
constexpr float kAmbient = 0.45f;
constexpr float kDiffuse = 0.6f;
const Vec3 kLightDirection{0.2, 0.1, 1.0};  // towards the light

void vertex_on_unit_sphere(double polar, double azimuth) {
  const double x = std::sin(polar) * std::cos(azimuth);
  const double y = std::sin(polar) * std::sin(azimuth);
  const double z = std::cos(polar);
  glNormal3d(x, y, z);
  glVertex3d(x, y, z);
}

// Vertices lie on the sphere, so the polygon sits inside it: a drawn ball never
// reaches further than the true one, which keeps the frustum skip conservative.
// One GL_TRIANGLES primitive, not a strip per stack: Mesa allocates per primitive
// when it replays a display list, and one primitive allocates least.
GLuint build_unit_sphere() {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (int stack = 0; stack < kSphereStacks; ++stack) {
    const double polar_top = std::numbers::pi * stack / kSphereStacks;
    const double polar_bottom = std::numbers::pi * (stack + 1) / kSphereStacks;
    for (int slice = 0; slice < kSphereSlices; ++slice) {
      const double azimuth = 2.0 * std::numbers::pi * slice / kSphereSlices;
      const double next = 2.0 * std::numbers::pi * (slice + 1) / kSphereSlices;
      // Counter-clockwise seen from outside: top-left, bottom-left, bottom-right, top-right.
      vertex_on_unit_sphere(polar_top, azimuth);
      vertex_on_unit_sphere(polar_bottom, azimuth);
      vertex_on_unit_sphere(polar_bottom, next);
      vertex_on_unit_sphere(polar_top, azimuth);
      vertex_on_unit_sphere(polar_bottom, next);
      vertex_on_unit_sphere(polar_top, next);
    }
  }
  glEnd();
  glEndList();
  return list;
}

// The cube [-1, 1]^3, each face wound counter-clockwise seen from outside.
GLuint build_unit_cube() {
  static const int kFaces[6][4][3] = {
      {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}}, {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}}, {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}, {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}}};
  static const int kNormals[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_QUADS);
  for (int face = 0; face < 6; ++face) {
    glNormal3i(kNormals[face][0], kNormals[face][1], kNormals[face][2]);
    for (const auto& corner : kFaces[face]) glVertex3i(corner[0], corner[1], corner[2]);
  }
  glEnd();
  glEndList();
  return list;
}

GLuint build_checker_texture() {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 2 RGB texels are 6 bytes, not padded to 4
  const unsigned char white[2 * 2 * 3] = {255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, white);
  return texture;
}

unsigned char to_byte(float value) {
  return static_cast<unsigned char>(std::clamp(value, 0.0f, 1.0f) * 255.0f + 0.5f);
}

void set_projection() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-kNearClip * half_width_tangent(), kNearClip * half_width_tangent(),
            -kNearClip * half_height_tangent(), kNearClip * half_height_tangent(), kNearClip, kFarClip);
  glMatrixMode(GL_MODELVIEW);
}

void set_fixed_state() {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);  // boxes scale unevenly
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glShadeModel(GL_SMOOTH);
  const GLfloat no_global_ambient[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_global_ambient);
}

// The view matrix (world to eye, GL's eye looks down -z), column-major.
void load_view(const CameraPose& pose) {
  const CameraBasis basis = camera_basis(pose);
  const Vec3& r = basis.right;
  const Vec3& u = basis.up;
  const Vec3& f = basis.forward;
  const Vec3& p = pose.position;
  const GLdouble view[16] = {r.x, u.x, -f.x, 0.0, r.y,        u.y,        -f.y,      0.0,
                             r.z, u.z, -f.z, 0.0, -dot(r, p), -dot(u, p), dot(f, p), 1.0};
  glLoadMatrixd(view);
}

void set_light(double level) {
  const float ambient = kAmbient * static_cast<float>(level);
  const float diffuse = kDiffuse * static_cast<float>(level);
  const GLfloat ambient_colour[4] = {ambient, ambient, ambient, 1.0f};
  const GLfloat diffuse_colour[4] = {diffuse, diffuse, diffuse, 1.0f};
  const Vec3 d = normalised(kLightDirection);
  const GLfloat direction[4] = {static_cast<GLfloat>(d.x), static_cast<GLfloat>(d.y),
                                static_cast<GLfloat>(d.z), 0.0f};
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient_colour);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse_colour);
  glLightfv(GL_LIGHT0, GL_POSITION, direction);  // after the view matrix: a direction in world coordinates
}

}  // namespace

struct CameraRenderer::Gl {
  OSMesaContext context = nullptr;
  GLuint sphere = 0;
  GLuint cube = 0;
  GLuint checker = 0;
  SceneFloor floor_in_texture{{1.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 1.0f}, 0.0};

  ~Gl() {
    if (!context) return;
    // Unbind first: OSMesa would otherwise keep a dangling current context, and a
    // later renderer allocated at the same address would think it is current.
    if (OSMesaGetCurrentContext() == context) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context);
  }
  void make_current(cv::Mat& target) {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, target.data, GL_UNSIGNED_BYTE, target.cols, target.rows))
      throw std::runtime_error("OSMesa: cannot make the camera's context current");
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image, as OpenCV has it
  }
  void draw_floor(const SceneFloor& floor, const Vec3& around);
  void draw_box(const SceneBox& box) const;
  void draw_ball(const SceneBall& ball) const;
};

CameraRenderer::CameraRenderer(cv::Size size)
    : gl_(std::make_unique<Gl>()), size_(size), bgra_(size, CV_8UC4), bgr_(size, CV_8UC3) {
  // llvmpipe's worker threads cost more than they save on a 208 x 160 frame, and a
  // simulator should use one core so that experiments can run side by side. A user
  // who sets LP_NUM_THREADS keeps their own choice.
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  gl_->context = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, nullptr);
  if (!gl_->context) throw std::runtime_error("OSMesa: cannot create an offscreen context");
  gl_->make_current(bgra_);
  glViewport(0, 0, size.width, size.height);
  set_projection();
  set_fixed_state();
  gl_->sphere = build_unit_sphere();
  gl_->cube = build_unit_cube();
  gl_->checker = build_checker_texture();
}

CameraRenderer::~CameraRenderer() = default;

void CameraRenderer::Gl::draw_floor(const SceneFloor& floor, const Vec3& around) {
  const bool colours_changed = floor.colour.r != floor_in_texture.colour.r ||
                               floor.colour.g != floor_in_texture.colour.g ||
                               floor.colour.b != floor_in_texture.colour.b ||
                               floor.second_colour.r != floor_in_texture.second_colour.r ||
                               floor.second_colour.g != floor_in_texture.second_colour.g ||
                               floor.second_colour.b != floor_in_texture.second_colour.b;
  glBindTexture(GL_TEXTURE_2D, checker);
  if (colours_changed) {  // the checker's two colours live in a 2 x 2 texture, updated only when they change
    const SceneColour& a = floor.colour;
    const SceneColour& b = floor.second_colour;
    const unsigned char texels[12] = {to_byte(a.r), to_byte(a.g), to_byte(a.b), to_byte(b.r),
                                      to_byte(b.g), to_byte(b.b), to_byte(b.r), to_byte(b.g),
                                      to_byte(b.b), to_byte(a.r), to_byte(a.g), to_byte(a.b)};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, texels);
    floor_in_texture = floor;
  }
  const double repeat = floor.tile_size > 0.0 ? 1.0 / (2.0 * floor.tile_size) : 0.0;  // two tiles per texture
  const double x0 = around.x - kFloorHalfSize, x1 = around.x + kFloorHalfSize;
  const double y0 = around.y - kFloorHalfSize, y1 = around.y + kFloorHalfSize;
  glEnable(GL_TEXTURE_2D);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_QUADS);
  glNormal3d(0.0, 0.0, 1.0);
  glTexCoord2d(x0 * repeat, y0 * repeat);
  glVertex3d(x0, y0, 0.0);
  glTexCoord2d(x1 * repeat, y0 * repeat);
  glVertex3d(x1, y0, 0.0);
  glTexCoord2d(x1 * repeat, y1 * repeat);
  glVertex3d(x1, y1, 0.0);
  glTexCoord2d(x0 * repeat, y1 * repeat);
  glVertex3d(x0, y1, 0.0);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

void CameraRenderer::Gl::draw_box(const SceneBox& box) const {
  const auto& m = box.rotation;  // row-major; GL wants column-major
  const GLdouble pose[16] = {m[0], m[3], m[6], 0.0, m[1],         m[4],         m[7],         0.0,
                             m[2], m[5], m[8], 0.0, box.centre.x, box.centre.y, box.centre.z, 1.0};
  glPushMatrix();
  glMultMatrixd(pose);
  glScaled(box.half_extents.x, box.half_extents.y, box.half_extents.z);
  glColor3f(box.colour.r, box.colour.g, box.colour.b);
  glCallList(cube);
  glPopMatrix();
}

void CameraRenderer::Gl::draw_ball(const SceneBall& ball) const {
  if (!ball.visible) return;
  glPushMatrix();
  glTranslated(ball.centre.x, ball.centre.y, ball.centre.z);
  glScaled(ball.radius, ball.radius, ball.radius);
  glColor3f(ball.colour.r, ball.colour.g, ball.colour.b);
  glCallList(sphere);
  glPopMatrix();
}

const cv::Mat& CameraRenderer::render(const CameraScene& scene) {
  return render_region(scene, cv::Rect(0, 0, size_.width, size_.height));
}

const cv::Mat& CameraRenderer::render_region(const CameraScene& scene, cv::Rect region) {
  region &= cv::Rect(0, 0, size_.width, size_.height);
  gl_->make_current(bgra_);
  // GL's window rows count from the bottom; the image's row 0 is the top.
  glEnable(GL_SCISSOR_TEST);
  glScissor(region.x, size_.height - region.y - region.height, region.width, region.height);
  const float level = static_cast<float>(scene.light_level);
  glClearColor(kRoomBackground.r * level, kRoomBackground.g * level, kRoomBackground.b * level, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load_view(scene.camera);
  set_light(scene.light_level);
  gl_->draw_floor(scene.floor, scene.camera.position);
  for (const SceneBox& box : scene.boxes) gl_->draw_box(box);
  gl_->draw_ball(scene.ball);
  glFinish();  // OSMesa writes the frame into bgra_ when the frame is finished
  glDisable(GL_SCISSOR_TEST);
  if (region.area() > 0) {
    cv::Mat region_bgr = bgr_(region);  // a header into bgr_: converting into it writes in place
    cv::cvtColor(bgra_(region), region_bgr, cv::COLOR_BGRA2BGR);
  }
  return bgr_;
}

}  // namespace klopfdog::sim
