#pragma once
// A small PDF 1.4 writer: pages of exact physical size, vector lines / rectangles / circles,
// text in the base-14 Helvetica fonts (no embedding needed; Latin-1 via WinAnsiEncoding) and
// JPEG images embedded as they are (DCTDecode). Enough for test reports and printable targets,
// without pulling a GUI toolkit into headless code. Units are PDF points (1/72 in), origin at the
// page's top-left corner, y down (converted internally).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fabricqa {

struct PdfPageSize {
  double width_pt, height_pt;
  static PdfPageSize A4() { return {595.2756, 841.8898}; }
  static PdfPageSize Letter() { return {612.0, 792.0}; }
};

inline constexpr double kPointsPerMm = 72.0 / 25.4;

enum class PdfFont { kRegular, kBold, kOblique };

class PdfDocument {
 public:
  explicit PdfDocument(std::string title = {});

  void NewPage(PdfPageSize size);
  const PdfPageSize& page_size() const { return page_size_; }
  int page_count() const { return static_cast<int>(pages_.size()); }

  void SetStrokeColor(double r, double g, double b);
  void SetFillColor(double r, double g, double b);
  void SetLineWidth(double width_pt);
  // Dash pattern for the following strokes; 0 = solid.
  void SetDash(double on_pt, double off_pt);
  void Line(double x0, double y0, double x1, double y1);
  void Polygon(const std::vector<cv::Point2d>& points, bool fill, bool stroke = false);
  void Rect(double x, double y, double w, double h, bool fill, bool stroke = true);
  void Circle(double cx, double cy, double radius, bool fill, bool stroke = false);
  // Text baseline at (x, y). UTF-8 input; characters outside Latin-1 print as '?'.
  void Text(double x, double y, const std::string& utf8, double size_pt, PdfFont font = PdfFont::kRegular);
  // Text reading upwards (rotated 90 deg counter-clockwise), baseline starting at (x, y).
  void TextUp(double x, double y, const std::string& utf8, double size_pt, PdfFont font = PdfFont::kRegular);
  double TextWidth(const std::string& utf8, double size_pt, PdfFont font = PdfFont::kRegular) const;
  // Word-wrapped text in a box of width w starting at baseline y; returns the y after the last line.
  double Paragraph(double x, double y, double w, const std::string& utf8, double size_pt,
                   PdfFont font = PdfFont::kRegular, double leading = 1.25);
  // An 8-bit grey or BGR image, JPEG-encoded at `quality`, drawn into the box (x, y, w, h).
  void Image(const cv::Mat& image, double x, double y, double w, double h, int quality = 90);

  std::string Serialize() const;
  void Save(const std::string& path) const;  // atomic

 private:
  struct Page {
    PdfPageSize size;
    std::string content;
    std::vector<int> images;  // indices into images_
  };
  struct EmbeddedImage {
    std::string jpeg;
    int width, height;
    bool grey;
  };
  Page& Current();
  double Y(double y) const { return page_size_.height_pt - y; }

  std::string title_;
  std::vector<Page> pages_;
  std::vector<EmbeddedImage> images_;
  PdfPageSize page_size_ = PdfPageSize::A4();
};

// UTF-8 -> WinAnsi (Latin-1 range) bytes; others become '?'.
std::string Utf8ToWinAnsi(const std::string& utf8);

}  // namespace fabricqa
