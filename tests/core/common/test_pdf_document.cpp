#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include <opencv2/core.hpp>

#include "core/common/pdf_document.h"

namespace fabricqa {
namespace {

std::string RunCommand(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  return out;
}

}  // namespace

TEST(PdfDocument, PopplerReadsTextPageSizeAndImages) {
  if (RunCommand("command -v pdftotext").empty()) GTEST_SKIP() << "poppler-utils not installed";
  PdfDocument pdf("Test report");
  pdf.NewPage(PdfPageSize::A4());
  pdf.Text(72, 72, "Specimen S-001 graded 3.5 (AATCC TM124)", 12, PdfFont::kBold);
  pdf.Text(72, 96, "Prüfer: Jürgen Weiß", 10);
  pdf.Paragraph(72, 120, 200, "a long paragraph that must wrap over several lines of the page", 10);
  cv::Mat image(60, 80, CV_8UC3, cv::Scalar(30, 120, 200));
  pdf.Image(image, 72, 200, 160, 120);
  pdf.Circle(300, 300, 20, true);
  pdf.NewPage(PdfPageSize::Letter());
  pdf.Line(0, 0, 100, 100);
  const std::string path = (std::filesystem::temp_directory_path() / "fqa_test.pdf").string();
  pdf.Save(path);

  const std::string text = RunCommand("pdftotext -layout '" + path + "' -");
  EXPECT_NE(text.find("Specimen S-001 graded 3.5"), std::string::npos) << text;
  EXPECT_NE(text.find("Jürgen Weiß"), std::string::npos) << text;
  const std::string info = RunCommand("pdfinfo '" + path + "'");
  EXPECT_NE(info.find("Pages:           2"), std::string::npos) << info;
  EXPECT_NE(info.find("595.276 x 841.89 pts (A4)"), std::string::npos) << info;
  const std::string images = RunCommand("pdfimages -list '" + path + "'");
  EXPECT_NE(images.find("jpeg"), std::string::npos) << images;
  EXPECT_EQ(RunCommand("pdfinfo '" + path + "' 2>&1 | grep -ci error"), "0\n");
}

TEST(PdfDocument, TextWidthUsesHelveticaMetrics) {
  PdfDocument pdf;
  EXPECT_NEAR(pdf.TextWidth("Hello", 10), (722 + 556 + 222 + 222 + 556) / 100.0, 1e-9);
  EXPECT_EQ(Utf8ToWinAnsi("a\xe4\xb8\xad" "b"), "a?b");
}

}  // namespace fabricqa
