#include "app/scene/setting_names.h"

namespace app {

const NameTable<Sampling>& sampling_names() {
  static const NameTable<Sampling> t({{Sampling::Collisions, "collisions"}, {Sampling::Time, "time"}});
  return t;
}

const NameTable<VelocityFrame>& frame_names() {
  static const NameTable<VelocityFrame> t({{VelocityFrame::Lab, "lab"}, {VelocityFrame::Cell, "cell"}});
  return t;
}

const NameTable<MovieFrames>& movie_frames_names() {
  static const NameTable<MovieFrames> t({{MovieFrames::Time, "time"}, {MovieFrames::Stroboscopic, "stroboscopic"}});
  return t;
}

const NameTable<Moment>& moment_names() {
  static const NameTable<Moment> t({{Moment::Perigee, "perigee"}, {Moment::Apogee, "apogee"}});
  return t;
}

const NameTable<render::ColorBy>& color_names() {
  static const NameTable<render::ColorBy> t(
      {{render::ColorBy::Vz, "vz"}, {render::ColorBy::Speed, "speed"}, {render::ColorBy::Uniform, "uniform"},
       {render::ColorBy::Spin, "spin"}, {render::ColorBy::SpinX, "spin_x"}});
  return t;
}

const NameTable<render::CameraPreset>& camera_names() {
  static const NameTable<render::CameraPreset> t({{render::CameraPreset::Auto, "auto"},
                                                  {render::CameraPreset::Front, "front"},
                                                  {render::CameraPreset::Side, "side"},
                                                  {render::CameraPreset::Oblique, "oblique"},
                                                  {render::CameraPreset::Explicit, "explicit"}});
  return t;
}

const NameTable<render::Backend>& backend_names() {
  static const NameTable<render::Backend> t(
      {{render::Backend::Auto, "auto"},
                                                  {render::Backend::Egl, "egl"},
                                                  {render::Backend::Llvmpipe, "llvmpipe"},
                                                  {render::Backend::Osmesa, "osmesa"}});
  return t;
}

}  // namespace app
