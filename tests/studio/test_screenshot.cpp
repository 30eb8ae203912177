// Checks what the scripted run (studio_scripted_run) left: a PNG of the whole window that
// is not blank, and a report saying the simulation advanced.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

TEST(StudioScripted, ScreenshotIsNotBlank) {
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(STUDIO_SHOT, &w, &h, &n, 3);
  ASSERT_NE(px, nullptr) << "no screenshot at " << STUDIO_SHOT;
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 800);
  double sum = 0, sum2 = 0;
  std::set<int> colours;
  const size_t count = static_cast<size_t>(w) * static_cast<size_t>(h);
  for (size_t i = 0; i < count; ++i) {
    const double y = 0.299 * px[3 * i] + 0.587 * px[3 * i + 1] + 0.114 * px[3 * i + 2];
    sum += y;
    sum2 += y * y;
    if (i % 7 == 0) colours.insert(px[3 * i] << 16 | px[3 * i + 1] << 8 | px[3 * i + 2]);
  }
  stbi_image_free(px);
  const double mean = sum / static_cast<double>(count);
  const double var = sum2 / static_cast<double>(count) - mean * mean;
  EXPECT_GT(std::sqrt(var), 10.0) << "luminance hardly varies: a blank window?";
  EXPECT_GT(colours.size(), 200u) << "too few colours for panels, plots and spheres";
}

TEST(StudioScripted, RunAdvanced) {
  std::ifstream f(STUDIO_REPORT);
  ASSERT_TRUE(f) << "no report at " << STUDIO_REPORT;
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("\"steps\": ([0-9]+)"))) << text;
  EXPECT_GT(std::stoll(m[1]), 100) << text;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("\"frames\": ([0-9]+)"))) << text;
  EXPECT_GT(std::stoll(m[1]), 5) << text;
  EXPECT_EQ(text.find("\"state\": \"failed\""), std::string::npos) << text;
}
