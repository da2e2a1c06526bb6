#include "perception/segmentation.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>

using namespace c2f::perception;

TEST(Segmentation, DarkObjectOnLightTable) {
  cv::Mat image(128, 128, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::rectangle(image, {50, 40}, {80, 90}, cv::Scalar(40, 40, 40), cv::FILLED);
  const cv::Mat mask = segment_objects(image);
  EXPECT_EQ(mask.at<uchar>(60, 60), 255);
  EXPECT_EQ(mask.at<uchar>(5, 5), 0);
  const auto blob = select_blob(mask);
  ASSERT_TRUE(blob);
  EXPECT_NEAR(blob->centroid_px.x, 65, 0.6);
  EXPECT_NEAR(blob->centroid_px.y, 65, 0.6);
  EXPECT_FALSE(blob->touches_border);
}

TEST(Segmentation, LightObjectOnDarkTableToo) {
  cv::Mat image(128, 128, CV_8UC1, cv::Scalar(30));
  cv::circle(image, {64, 64}, 20, cv::Scalar(220), cv::FILLED);
  const auto blob = select_blob(segment_objects(image));
  ASSERT_TRUE(blob);
  EXPECT_NEAR(blob->area_px, 3.14159 * 20 * 20, 60);
}

TEST(Segmentation, PrefersTheLargeBlobNearestTheCentre) {
  cv::Mat image(128, 128, CV_8UC1, cv::Scalar(200));
  cv::rectangle(image, {2, 2}, {40, 40}, cv::Scalar(40), cv::FILLED);      // larger, off-centre
  cv::rectangle(image, {55, 55}, {80, 80}, cv::Scalar(40), cv::FILLED);    // central
  cv::rectangle(image, {63, 100}, {65, 102}, cv::Scalar(40), cv::FILLED);  // speck
  const auto blob = select_blob(segment_objects(image));
  ASSERT_TRUE(blob);
  EXPECT_NEAR(blob->centroid_px.x, 67.5, 0.6);
  EXPECT_NEAR(blob->centroid_px.y, 67.5, 0.6);
}

TEST(Segmentation, CutOffObjectTouchesBorder) {
  cv::Mat image(128, 128, CV_8UC1, cv::Scalar(200));
  cv::rectangle(image, {100, 50}, {127, 80}, cv::Scalar(40), cv::FILLED);
  const auto blob = select_blob(segment_objects(image));
  ASSERT_TRUE(blob);
  EXPECT_TRUE(blob->touches_border);
}

TEST(Segmentation, EmptySceneHasNoBlob) {
  cv::Mat image(64, 64, CV_8UC1, cv::Scalar(128));
  cv::randn(image, 128, 3);
  EXPECT_FALSE(select_blob(segment_objects(image)).has_value());
}

TEST(Segmentation, RejectsBadImages) {
  EXPECT_THROW(segment_objects(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(segment_objects(cv::Mat(8, 8, CV_32FC1, cv::Scalar(0))), std::invalid_argument);
}

TEST(Segmentation, PrefersAnObjectWhollyInViewOverTheTableEdge) {
  // The floor beyond the table's edge fills the right third; the object sits left of centre.
  cv::Mat image(128, 128, CV_8UC1, cv::Scalar(200));
  cv::rectangle(image, {86, 0}, {127, 127}, cv::Scalar(40), cv::FILLED);
  cv::rectangle(image, {30, 50}, {50, 70}, cv::Scalar(40), cv::FILLED);
  const auto blob = select_blob(segment_objects(image));
  ASSERT_TRUE(blob);
  EXPECT_FALSE(blob->touches_border);
  EXPECT_NEAR(blob->centroid_px.x, 40, 0.6);
}
