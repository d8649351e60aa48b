#include "core/calib/target_pdf.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "core/calib/synthetic_target.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/pdf_document.h"

namespace fabricqa {

PaperSize ParsePaperSize(const std::string& name) {
  if (name == "a4" || name == "A4") return PaperSize::kA4;
  if (name == "letter" || name == "Letter") return PaperSize::kLetter;
  ThrowUsage("unknown paper '" + name + "': use a4 or letter");
}

void PaperSizePt(PaperSize paper, double& w, double& h) {
  const PdfPageSize size = paper == PaperSize::kA4 ? PdfPageSize::A4() : PdfPageSize::Letter();
  w = size.width_pt;
  h = size.height_pt;
}

namespace {

std::string Num(double v) { return cv::format("%g", v); }

// One sheet drawn in mm with the origin at the paper's top-left and y down (the target frame's
// orientation as a camera sees it), on a page of the shared PDF writer.
class Page {
 public:
  explicit Page(PdfDocument& pdf) : pdf_(pdf) {}
  static cv::Point2d Pt(double x_mm, double y_mm) { return {x_mm * kPointsPerMm, y_mm * kPointsPerMm}; }

  void Polygon(const std::vector<cv::Point2d>& pts) {
    std::vector<cv::Point2d> points;
    for (const auto& p : pts) points.push_back(Pt(p.x, p.y));
    pdf_.Polygon(points, true);
  }
  void Circle(double cx, double cy, double r) { pdf_.Circle(cx * kPointsPerMm, cy * kPointsPerMm, r * kPointsPerMm, true); }
  void Line(double x0, double y0, double x1, double y1, double width_mm, bool dashed = false) {
    pdf_.SetLineWidth(width_mm * kPointsPerMm);
    pdf_.SetDash(dashed ? 6 : 0, dashed ? 4 : 0);
    pdf_.Line(x0 * kPointsPerMm, y0 * kPointsPerMm, x1 * kPointsPerMm, y1 * kPointsPerMm);
  }
  void Text(double x, double y, double size_pt, const std::string& text, bool bold = false) {
    pdf_.Text(x * kPointsPerMm, y * kPointsPerMm, text, size_pt, bold ? PdfFont::kBold : PdfFont::kRegular);
  }
  // Reading upwards, for the vertical ruler's labels.
  void TextUp(double x, double y, double size_pt, const std::string& text) {
    pdf_.TextUp(x * kPointsPerMm, y * kPointsPerMm, text, size_pt);
  }

 private:
  PdfDocument& pdf_;
};

// A ruler with 1 mm ticks from (x, y) along x (or y): checks the printer's scale in both axes.
void Ruler(Page& page, double x, double y, double length_mm, bool vertical) {
  for (int mm = 0; mm <= int(length_mm); ++mm) {
    const double tick = mm % 10 == 0 ? 4.0 : mm % 5 == 0 ? 2.8 : 1.8;
    if (vertical) page.Line(x, y + mm, x + tick, y + mm, 0.15);
    else page.Line(x + mm, y, x + mm, y - tick, 0.15);
    if (mm % 10 == 0) {
      if (vertical) page.TextUp(x + 6.5, y + mm - 1, 6, std::to_string(mm));
      else page.Text(x + mm - 1.2, y - 5.5, 6, std::to_string(mm));
    }
  }
  if (vertical) page.Line(x, y, x, y + length_mm, 0.2);
  else page.Line(x, y, x + length_mm, y, 0.2);
}

struct Shapes {
  std::vector<std::vector<cv::Point2d>> polygons;  // target frame, mm
  std::vector<cv::Vec3d> circles;                  // x, y, r in the target frame
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;          // extent including a quiet border
  double fold_y = std::nan("");                    // two-plane: the fold line in the page frame
};

Shapes PlanarShapes(const TargetSpec& spec) {
  Shapes s;
  if (spec.type == TargetType::kCircles || spec.type == TargetType::kAsymmetricCircles) {
    for (const auto& p : TargetObjectPoints(spec)) s.circles.emplace_back(p.x, p.y, spec.diameter / 2);
  } else {
    for (const auto& poly : TargetDarkPolygons(spec)) {
      std::vector<cv::Point2d> p2;
      for (const auto& p : poly) p2.emplace_back(p.x, p.y);
      s.polygons.push_back(p2);
    }
  }
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (const auto& poly : s.polygons)
    for (const auto& p : poly) grow(p.x, p.y);
  for (const auto& c : s.circles) grow(c[0] - c[2], c[1] - c[2]), grow(c[0] + c[2], c[1] + c[2]);
  // Detectors need a white border around the pattern: one pitch for circles, half a square else.
  const double border = s.circles.empty() ? 0.5 * spec.spacing : spec.spacing;
  s.x0 = x0 - border, s.y0 = y0 - border, s.x1 = x1 + border, s.y1 = y1 + border;
  return s;
}

Shapes TwoPlaneSheet(const TargetSpec& spec, int plane) {
  // One plane flat: x along the fold, y away from it; the fold at y = 0 on the sheet.
  Shapes s;
  for (int id = plane * spec.cols * spec.rows; id < (plane + 1) * spec.cols * spec.rows; ++id) {
    const cv::Point2f p = TwoPlaneLocalPoint(spec, id);
    s.circles.emplace_back(p.x, p.y, spec.diameter / 2);
  }
  const double half = 0.5 * (spec.cols - 1) * spec.spacing + spec.spacing;
  s.x0 = -half, s.x1 = half;
  s.y0 = 0;
  s.y1 = spec.fold_offset + (spec.rows - 1) * spec.spacing + spec.spacing;
  s.fold_y = 0;
  return s;
}

void DrawSheet(PdfDocument& pdf, const Shapes& shapes, const TargetSpec& spec, PaperSize paper,
               const std::string& title, const std::string& subtitle) {
  double w_pt, h_pt;
  PaperSizePt(paper, w_pt, h_pt);
  const double w_mm = w_pt / kPointsPerMm, h_mm = h_pt / kPointsPerMm;
  const double margin = 12, footer = 40;  // rulers and notes below the target
  const double avail_w = w_mm - 2 * margin - 10, avail_h = h_mm - 2 * margin - footer - 10;
  const double tw = shapes.x1 - shapes.x0, th = shapes.y1 - shapes.y0;
  bool rotate = false;
  if (tw > avail_w || th > avail_h) {
    if (th <= avail_w && tw <= avail_h) {
      rotate = true;
    } else {
      ThrowUsage(cv::format("the target (%.0f x %.0f mm with its white border) does not fit on %s with margins "
                            "(%.0f x %.0f mm usable): choose a smaller --spacing, fewer --cols/--rows, or the other "
                            "paper size",
                            tw, th, paper == PaperSize::kA4 ? "A4" : "Letter", avail_w, avail_h));
    }
  }
  pdf.NewPage(paper == PaperSize::kA4 ? PdfPageSize::A4() : PdfPageSize::Letter());
  Page page(pdf);
  const double box_w = rotate ? th : tw, box_h = rotate ? tw : th;
  const double left = margin + 10 + 0.5 * (avail_w - box_w), top = margin + 0.5 * (avail_h - box_h);
  // Target frame -> sheet (mm, y down). Rotation by 90 deg is a rigid motion: no mirroring.
  auto map = [&](double x, double y) {
    if (!rotate) return cv::Point2d(left + (x - shapes.x0), top + (y - shapes.y0));
    return cv::Point2d(left + (shapes.y1 - y), top + (x - shapes.x0));
  };
  page.Line(left, top, left + box_w, top, 0.1, true);
  page.Line(left + box_w, top, left + box_w, top + box_h, 0.1, true);
  page.Line(left + box_w, top + box_h, left, top + box_h, 0.1, true);
  page.Line(left, top + box_h, left, top, 0.1, true);
  for (const auto& poly : shapes.polygons) {
    std::vector<cv::Point2d> p;
    for (const auto& q : poly) p.push_back(map(q.x, q.y));
    page.Polygon(p);
  }
  for (const auto& c : shapes.circles) {
    const cv::Point2d p = map(c[0], c[1]);
    page.Circle(p.x, p.y, c[2]);
  }
  if (!std::isnan(shapes.fold_y)) {
    const cv::Point2d a = map(shapes.x0, shapes.fold_y), b = map(shapes.x1, shapes.fold_y);
    page.Line(a.x, a.y, b.x, b.y, 0.3, true);
    page.Text(a.x + 2, a.y + 4, 8, cv::format("fold line (first row's centres %.1f mm from it)", spec.fold_offset));
  }
  // Footer: rulers and the instructions.
  const double ruler_len = std::floor(std::min(150.0, w_mm - 2 * margin - 20) / 10) * 10;
  const double fy = h_mm - margin - footer + 10;
  Ruler(page, margin + 10, fy, ruler_len, false);
  Ruler(page, margin, margin, std::floor(std::min(100.0, avail_h) / 10) * 10, true);
  page.Text(margin + 10, fy + 10, 11, "PRINT AT 100 % (ACTUAL SIZE), NO FIT-TO-PAGE, NO SCALING.", true);
  page.Text(margin + 10, fy + 16, 9,
            "Check: the ruler above must measure exactly " + std::to_string(int(ruler_len)) +
                " mm; the vertical one on the left 100 mm.");
  page.Text(margin + 10, fy + 22, 9, title);
  if (!subtitle.empty()) page.Text(margin + 10, fy + 28, 9, subtitle);
}

}  // namespace

std::string TargetPdf(const TargetSpec& spec, PaperSize paper) {
  spec.Check();
  PdfDocument pdf("FabricQA calibration target: " + spec.Text());
  if (spec.type == TargetType::kTwoPlaneCircles) {
    for (int plane = 0; plane < 2; ++plane) {
      DrawSheet(pdf, TwoPlaneSheet(spec, plane), spec, paper,
                                "FabricQA two-plane target, plane " + std::to_string(plane + 1) + " of 2: " + spec.Text(),
                                "Mount both sheets on flat boards meeting at the fold lines at 90 deg, the V opening "
                                "towards the cameras.");
    }
  } else {
    DrawSheet(pdf, PlanarShapes(spec), spec, paper, "FabricQA calibration target: " + spec.Text(),
                              "Mount flat and rigid. fabricqa-cli calibrate --target " + TargetTypeName(spec.type) +
                                  " --cols " + std::to_string(spec.cols) + " --rows " + std::to_string(spec.rows) +
                                  " --spacing " + Num(spec.spacing));
  }
  return pdf.Serialize();
}

void WriteTargetPdf(const std::string& path, const TargetSpec& spec, PaperSize paper) {
  WriteFileAtomically(path, TargetPdf(spec, paper));
}

}  // namespace fabricqa
