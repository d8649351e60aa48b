#include "core/common/pdf_document.h"

#include <cstdio>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

// Helvetica advance widths (1/1000 em) for ASCII 32..126, from the base-14 font metrics.
constexpr short kHelveticaWidths[95] = {
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278, 556, 556, 556,
    556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556, 1015, 667, 667, 722, 722, 667,
    611, 778, 722, 278, 500, 667, 556, 833, 722, 778, 667, 778, 722, 667, 611, 722, 667, 944, 667,
    667, 611, 278, 278, 278, 469, 556, 333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500,
    222, 833, 556, 556, 556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584};

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  std::string s = buffer;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s.empty() || s == "-" ? "0" : s;
}

std::string EscapePdfString(const std::string& bytes) {
  std::string out;
  for (unsigned char c : bytes) {
    if (c == '(' || c == ')' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 32 || c > 126) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\%03o", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

const char* FontResource(PdfFont font) {
  switch (font) {
    case PdfFont::kRegular: return "F1";
    case PdfFont::kBold: return "F2";
    case PdfFont::kOblique: return "F3";
  }
  return "F1";
}

}  // namespace

std::string Utf8ToWinAnsi(const std::string& utf8) {
  std::string out;
  for (std::size_t i = 0; i < utf8.size();) {
    const unsigned char c = static_cast<unsigned char>(utf8[i]);
    unsigned cp = 0;
    int len = 1;
    if (c < 0x80) cp = c;
    else if ((c & 0xE0) == 0xC0 && i + 1 < utf8.size()) cp = ((c & 0x1F) << 6) | (utf8[i + 1] & 0x3F), len = 2;
    else if ((c & 0xF0) == 0xE0) cp = 0xFFFF, len = 3;
    else if ((c & 0xF8) == 0xF0) cp = 0xFFFF, len = 4;
    else cp = '?';
    // Curly quotes, dashes and the euro sign sit at WinAnsi's 0x80-0x9F.
    switch (cp) {
      case 0x2013: out += '\x96'; break;
      case 0x2014: out += '\x97'; break;
      default: out += (cp >= 0x20 && cp <= 0xFF && !(cp >= 0x7F && cp < 0xA0)) ? static_cast<char>(cp) : '?';
    }
    i += static_cast<std::size_t>(len);
  }
  return out;
}

PdfDocument::PdfDocument(std::string title) : title_(std::move(title)) {}

void PdfDocument::NewPage(PdfPageSize size) {
  page_size_ = size;
  pages_.push_back({size, {}, {}});
}

PdfDocument::Page& PdfDocument::Current() {
  if (pages_.empty()) NewPage(page_size_);
  return pages_.back();
}

void PdfDocument::SetStrokeColor(double r, double g, double b) {
  Current().content += Num(r) + " " + Num(g) + " " + Num(b) + " RG\n";
}
void PdfDocument::SetFillColor(double r, double g, double b) {
  Current().content += Num(r) + " " + Num(g) + " " + Num(b) + " rg\n";
}
void PdfDocument::SetLineWidth(double w) { Current().content += Num(w) + " w\n"; }

void PdfDocument::SetDash(double on_pt, double off_pt) {
  Current().content += on_pt > 0 ? "[" + Num(on_pt) + " " + Num(off_pt) + "] 0 d\n" : std::string("[] 0 d\n");
}

void PdfDocument::Polygon(const std::vector<cv::Point2d>& points, bool fill, bool stroke) {
  if (points.size() < 2 || (!fill && !stroke)) return;
  std::string& c = Current().content;
  for (std::size_t i = 0; i < points.size(); ++i) {
    c += Num(points[i].x) + " " + Num(Y(points[i].y)) + (i == 0 ? " m\n" : " l\n");
  }
  c += fill && stroke ? "b\n" : fill ? "h f\n" : "s\n";
}

void PdfDocument::Line(double x0, double y0, double x1, double y1) {
  Current().content += Num(x0) + " " + Num(Y(y0)) + " m " + Num(x1) + " " + Num(Y(y1)) + " l S\n";
}

void PdfDocument::Rect(double x, double y, double w, double h, bool fill, bool stroke) {
  if (!fill && !stroke) return;
  Current().content += Num(x) + " " + Num(Y(y + h)) + " " + Num(w) + " " + Num(h) + " re " +
                       (fill && stroke ? "B" : fill ? "f" : "S") + "\n";
}

void PdfDocument::Circle(double cx, double cy, double r, bool fill, bool stroke) {
  if (!fill && !stroke) return;
  // Four cubic Beziers; kappa places the control points for a circle within 0.03 %.
  const double k = 0.5522847498 * r;
  const double y = Y(cy);
  std::string& c = Current().content;
  c += Num(cx + r) + " " + Num(y) + " m ";
  c += Num(cx + r) + " " + Num(y + k) + " " + Num(cx + k) + " " + Num(y + r) + " " + Num(cx) + " " + Num(y + r) + " c ";
  c += Num(cx - k) + " " + Num(y + r) + " " + Num(cx - r) + " " + Num(y + k) + " " + Num(cx - r) + " " + Num(y) + " c ";
  c += Num(cx - r) + " " + Num(y - k) + " " + Num(cx - k) + " " + Num(y - r) + " " + Num(cx) + " " + Num(y - r) + " c ";
  c += Num(cx + k) + " " + Num(y - r) + " " + Num(cx + r) + " " + Num(y - k) + " " + Num(cx + r) + " " + Num(y) + " c ";
  c += fill && stroke ? "b\n" : fill ? "f\n" : "s\n";
}

void PdfDocument::Text(double x, double y, const std::string& utf8, double size, PdfFont font) {
  Current().content += "BT /" + std::string(FontResource(font)) + " " + Num(size) + " Tf " + Num(x) + " " +
                       Num(Y(y)) + " Td (" + EscapePdfString(Utf8ToWinAnsi(utf8)) + ") Tj ET\n";
}

void PdfDocument::TextUp(double x, double y, const std::string& utf8, double size, PdfFont font) {
  Current().content += "BT /" + std::string(FontResource(font)) + " " + Num(size) + " Tf 0 1 -1 0 " + Num(x) + " " +
                       Num(Y(y)) + " Tm (" + EscapePdfString(Utf8ToWinAnsi(utf8)) + ") Tj ET\n";
}

double PdfDocument::TextWidth(const std::string& utf8, double size, PdfFont font) const {
  double units = 0;
  for (unsigned char c : Utf8ToWinAnsi(utf8)) units += (c >= 32 && c <= 126) ? kHelveticaWidths[c - 32] : 556;
  // Helvetica-Bold runs about 6 % wider on average; close enough for layout.
  if (font == PdfFont::kBold) units *= 1.06;
  return units * size / 1000.0;
}

double PdfDocument::Paragraph(double x, double y, double w, const std::string& utf8, double size, PdfFont font,
                              double leading) {
  std::istringstream words(utf8);
  std::string word, line;
  const auto flush = [&]() {
    if (line.empty()) return;
    Text(x, y, line, size, font);
    y += size * leading;
    line.clear();
  };
  while (words >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && TextWidth(candidate, size, font) > w) {
      flush();
      line = word;
    } else {
      line = candidate;
    }
  }
  flush();
  return y;
}

void PdfDocument::Image(const cv::Mat& image, double x, double y, double w, double h, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    ThrowBadInput("PDF images must be 8-bit grey or BGR");
  }
  std::vector<uchar> jpeg;
  cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
  images_.push_back({std::string(jpeg.begin(), jpeg.end()), image.cols, image.rows, image.channels() == 1});
  Page& page = Current();
  page.images.push_back(static_cast<int>(images_.size()) - 1);
  page.content += "q " + Num(w) + " 0 0 " + Num(h) + " " + Num(x) + " " + Num(Y(y + h)) + " cm /Im" +
                  std::to_string(images_.size() - 1) + " Do Q\n";
}

std::string PdfDocument::Serialize() const {
  // Object numbers: 1 catalog, 2 pages, 3-5 fonts, 6 info, then per image one object, then per
  // page a page object and its content stream.
  std::vector<std::string> objects;
  objects.push_back("<< /Type /Catalog /Pages 2 0 R >>");
  const int first_image = 7;
  const int first_page = first_image + static_cast<int>(images_.size());
  std::string kids;
  for (std::size_t i = 0; i < pages_.size(); ++i) kids += std::to_string(first_page + 2 * static_cast<int>(i)) + " 0 R ";
  objects.push_back("<< /Type /Pages /Kids [" + kids + "] /Count " + std::to_string(pages_.size()) + " >>");
  for (const char* base : {"Helvetica", "Helvetica-Bold", "Helvetica-Oblique"}) {
    objects.push_back(std::string("<< /Type /Font /Subtype /Type1 /BaseFont /") + base +
                      " /Encoding /WinAnsiEncoding >>");
  }
  objects.push_back("<< /Title (" + EscapePdfString(Utf8ToWinAnsi(title_)) + ") /Producer (FabricQA) >>");
  for (const EmbeddedImage& im : images_) {
    objects.push_back("<< /Type /XObject /Subtype /Image /Width " + std::to_string(im.width) + " /Height " +
                      std::to_string(im.height) + " /ColorSpace /" + (im.grey ? "DeviceGray" : "DeviceRGB") +
                      " /BitsPerComponent 8 /Filter /DCTDecode /Length " + std::to_string(im.jpeg.size()) +
                      " >>\nstream\n" + im.jpeg + "\nendstream");
  }
  for (std::size_t i = 0; i < pages_.size(); ++i) {
    const Page& p = pages_[i];
    std::string xobjects;
    for (int index : p.images) xobjects += "/Im" + std::to_string(index) + " " + std::to_string(first_image + index) + " 0 R ";
    objects.push_back("<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + Num(p.size.width_pt) + " " +
                      Num(p.size.height_pt) + "] /Resources << /Font << /F1 3 0 R /F2 4 0 R /F3 5 0 R >> /XObject << " +
                      xobjects + ">> >> /Contents " + std::to_string(first_page + 2 * static_cast<int>(i) + 1) + " 0 R >>");
    objects.push_back("<< /Length " + std::to_string(p.content.size()) + " >>\nstream\n" + p.content + "endstream");
  }
  std::string out = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(out.size());
    out += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = out.size();
  out += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (std::size_t off : offsets) {
    char line[24];
    std::snprintf(line, sizeof line, "%010zu 00000 n \n", off);
    out += line;
  }
  out += "trailer\n<< /Size " + std::to_string(objects.size() + 1) + " /Root 1 0 R /Info 6 0 R >>\nstartxref\n" +
         std::to_string(xref) + "\n%%EOF\n";
  return out;
}

void PdfDocument::Save(const std::string& path) const {
  if (pages_.empty()) ThrowBadInput("PDF '" + path + "' has no pages");
  WriteFileAtomically(path, Serialize());
}

}  // namespace fabricqa
