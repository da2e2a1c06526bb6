#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "robot/camera/camera_file.hpp"
#include "robot/camera/eye_in_hand_camera.hpp"
#include "robot/camera/real_to_sim_model.hpp"
#include "robot/camera/tactip_preprocess.hpp"
#include "robot/camera/tactip_sensor.hpp"
#include "robot/camera/video_source.hpp"

namespace c2f::robot::camera {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("c2f_robot_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

CameraFile example_file() {
  CameraFile f;
  f.intrinsics = {64, 48, 50.0, 51.0, 32.5, 23.5};
  f.distortion_coefficients = (cv::Mat_<double>(1, 5) << 0.01, -0.002, 0, 0, 0);
  f.transform = Eigen::Translation3d(0.01, 0.02, 0.05) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  return f;
}

std::string load_error(const std::string& path, const std::string& field) {
  try {
    load_camera_file(path, field);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CameraFile, RoundTrips) {
  TempDir dir;
  const std::string path = dir.file("calib.yml");
  save_camera_file(path, example_file(), "T_flange_camera");
  const CameraFile f = load_camera_file(path, "T_flange_camera");
  EXPECT_EQ(f.intrinsics.width_px, 64);
  EXPECT_DOUBLE_EQ(f.intrinsics.fy_px, 51.0);
  EXPECT_DOUBLE_EQ(f.intrinsics.cx_px, 32.5);
  EXPECT_EQ(f.distortion_coefficients.cols, 5);
  EXPECT_TRUE(f.transform.isApprox(example_file().transform, 1e-12));
}

TEST(CameraFile, ErrorsNameTheFileAndTheField) {
  TempDir dir;
  EXPECT_EQ(load_error(dir.file("none.yml"), "T_flange_camera"), dir.file("none.yml") + ": cannot open");
  const std::string path = dir.file("calib.yml");
  save_camera_file(path, example_file(), "T_flange_camera");
  EXPECT_EQ(load_error(path, "T_table_camera"), path + ": field 'T_table_camera': missing");

  std::ofstream(dir.file("bad.yml")) << "%YAML:1.0\nimage_width: 64\nimage_height: 48\n"
                                        "camera_matrix: !!opencv-matrix\n  rows: 2\n  cols: 2\n  dt: d\n"
                                        "  data: [1, 0, 0, 1]\n";
  EXPECT_EQ(load_error(dir.file("bad.yml"), "T_flange_camera"),
            dir.file("bad.yml") + ": field 'camera_matrix': expected a 3x3 matrix, got 2x2");
  std::ofstream(dir.file("width.yml")) << "%YAML:1.0\nimage_width: wide\n";
  EXPECT_EQ(load_error(dir.file("width.yml"), "T_flange_camera"),
            dir.file("width.yml") + ": field 'image_width': expected an integer");
  std::ofstream(dir.file("garbage.yml")) << "%YAML:1.0\n: : [\n";
  EXPECT_NE(load_error(dir.file("garbage.yml"), "T_flange_camera").find(dir.file("garbage.yml")), std::string::npos);

  CameraFile skewed = example_file();
  skewed.transform.matrix()(0, 0) = 2.0;
  save_camera_file(dir.file("skew.yml"), skewed, "T_flange_camera");
  EXPECT_EQ(load_error(dir.file("skew.yml"), "T_flange_camera"),
            dir.file("skew.yml") + ": field 'T_flange_camera': the upper-left 3x3 block is not a rotation");
}

TEST(VideoSource, MissingSourcesAreClearErrors) {
  try {
    VideoSource source("/nonexistent/run.avi");
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open camera '/nonexistent/run.avi'"), std::string::npos);
  }
  EXPECT_THROW(VideoSource(""), SensorError);
}

TEST(VideoSource, ReplaysAnImageSequenceAndEndsClearly) {
  TempDir dir;
  for (int i = 0; i < 3; ++i) {
    cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(40 * i, 0, 0));
    cv::imwrite(dir.file(cv::format("frame_%03d.png", i)), frame);
  }
  VideoSource source(dir.file("frame_%03d.png"));
  for (int i = 0; i < 3; ++i) {
    const cv::Mat frame = source.read();
    EXPECT_EQ(frame.size(), cv::Size(64, 48));
    EXPECT_EQ(frame.at<cv::Vec3b>(10, 10)[0], 40 * i);
  }
  EXPECT_THROW(source.read(), SensorError);
}

TEST(EyeInHandCamera, UndistortsAndChecksTheFrameSize) {
  TempDir dir;
  for (int i = 0; i < 2; ++i)
    cv::imwrite(dir.file(cv::format("cam_%03d.png", i)), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(90)));
  save_camera_file(dir.file("calib.yml"), example_file(), "T_flange_camera");
  EyeInHandCamera camera(dir.file("cam_%03d.png"), dir.file("calib.yml"));
  const cv::Mat image = camera.image();
  EXPECT_EQ(image.type(), CV_8UC3);
  EXPECT_EQ(image.size(), cv::Size(64, 48));
  EXPECT_DOUBLE_EQ(camera.calibration().intrinsics.fx_px, 50.0);

  CameraFile other = example_file();
  other.intrinsics.width_px = 640;
  save_camera_file(dir.file("other.yml"), other, "T_flange_camera");
  EyeInHandCamera mismatched(dir.file("cam_%03d.png"), dir.file("other.yml"));
  try {
    mismatched.image();
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("delivers 64x48 frames but"), std::string::npos) << e.what();
  }
}

cv::Mat pin_image() {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(20, 20, 20));
  for (int y = 30; y < 220; y += 16) {
    for (int x = 70; x < 260; x += 16) cv::circle(frame, {x, y}, 4, cv::Scalar(230, 230, 230), cv::FILLED);
  }
  return frame;
}

TEST(TactipPreprocess, CropsGreysThresholdsAndResizes) {
  TactipPreprocess params;
  params.crop_px = cv::Rect(60, 20, 200, 200);
  params.output_size_px = 64;
  const cv::Mat out = preprocess_tactip(pin_image(), params);
  EXPECT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.size(), cv::Size(64, 64));
  double lo = 0, hi = 0;
  cv::minMaxLoc(out, &lo, &hi);
  EXPECT_EQ(lo, 0);
  EXPECT_GT(hi, 200);  // the pins survive the threshold
  params.crop_px = cv::Rect(200, 100, 200, 200);
  try {
    preprocess_tactip(pin_image(), params);
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit the 320x240 frame"), std::string::npos) << e.what();
  }
  params.crop_px = {};
  params.threshold_block_px = 4;
  EXPECT_THROW(preprocess_tactip(pin_image(), params), SensorError);
}

/// A parameter-free Caffe network: y = 1 - x (the Power layer), i.e. an image inverter. It
/// stands in for a trained real-to-sim generator: the same loading and inference path.
void write_inverter(const std::string& path, int size) {
  std::ofstream(path) << "name: \"invert\"\n"
                         "input: \"data\"\ninput_dim: 1\ninput_dim: 1\ninput_dim: "
                      << size << "\ninput_dim: " << size
                      << "\n"
                         "layer { name: \"invert\" type: \"Power\" bottom: \"data\" top: \"out\"\n"
                         "  power_param { power: 1 scale: -1 shift: 1 } }\n";
}

TEST(RealToSimModel, RunsAnOpenCvDnnNetwork) {
  TempDir dir;
  write_inverter(dir.file("invert.prototxt"), 64);
  RealToSimModel model(dir.file("invert.prototxt"));
  cv::Mat in(64, 64, CV_8UC1, cv::Scalar(0));
  cv::rectangle(in, cv::Rect(10, 10, 20, 20), cv::Scalar(255), cv::FILLED);
  const cv::Mat out = model.translate(in);
  ASSERT_EQ(out.type(), CV_8UC1);
  ASSERT_EQ(out.size(), in.size());
  EXPECT_EQ(out.at<std::uint8_t>(15, 15), 0);
  EXPECT_EQ(out.at<std::uint8_t>(50, 50), 255);
}

TEST(RealToSimModel, BadFilesAreClearErrors) {
  TempDir dir;
  try {
    RealToSimModel model(dir.file("missing.onnx"));
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_EQ(std::string(e.what()), "real-to-sim model '" + dir.file("missing.onnx") + "': no such file");
  }
  std::ofstream(dir.file("junk.onnx")) << "this is not a network";
  try {
    RealToSimModel model(dir.file("junk.onnx"));
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("OpenCV dnn cannot read it"), std::string::npos) << e.what();
  }
}

TEST(TactipSensor, WithoutAModelSaysSoAndWithOneTranslates) {
  TempDir dir;
  for (int i = 0; i < 2; ++i) cv::imwrite(dir.file(cv::format("tac_%03d.png", i)), pin_image());
  TactipPreprocess params;
  params.crop_px = cv::Rect(60, 20, 200, 200);
  TactipSensor bare(std::make_unique<VideoSource>(dir.file("tac_%03d.png")), params, nullptr, {});
  try {
    bare.image();
    FAIL();
  } catch (const SensorError& e) {
    EXPECT_NE(std::string(e.what()).find("no real-to-sim model given (--tactile-model FILE)"), std::string::npos);
  }
  EXPECT_EQ(bare.preprocessed().size(), cv::Size(64, 64));

  write_inverter(dir.file("invert.prototxt"), 64);
  TactipSensor sensor(std::make_unique<VideoSource>(dir.file("tac_%03d.png")), params,
                      std::make_unique<RealToSimModel>(dir.file("invert.prototxt")), {});
  const cv::Mat translated = sensor.image();
  const cv::Mat raw = preprocess_tactip(pin_image(), params);
  cv::Mat expected;
  cv::subtract(cv::Scalar(255), raw, expected);
  EXPECT_LE(cv::norm(translated, expected, cv::NORM_INF), 1.0);
}

}  // namespace
}  // namespace c2f::robot::camera
