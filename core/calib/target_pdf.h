#pragma once
// Printable calibration targets: a PDF at exact physical scale (vector drawing, 1 mm = 72/25.4 pt)
// on A4 or Letter, with a millimetre ruler in x and y to check the printer's scale and the note
// "print at 100 %, no fit-to-page". The two-plane target is printed as two pages (one per plane,
// fold line marked) to be mounted at 90 deg. A small PDF writer of our own: base-14 Helvetica,
// rectangles, Bezier circles, lines.
#include <string>

#include "core/calib/targets.h"

namespace fabricqa {

enum class PaperSize { kA4, kLetter };
PaperSize ParsePaperSize(const std::string& name);  // "a4" / "letter"; Error(kUsage) otherwise
// Width, height in points (A4 595.28 x 841.89, Letter 612 x 792).
void PaperSizePt(PaperSize paper, double& width_pt, double& height_pt);

// The PDF file's bytes. Throws Error(kUsage) when the target does not fit the paper.
std::string TargetPdf(const TargetSpec& spec, PaperSize paper);
void WriteTargetPdf(const std::string& path, const TargetSpec& spec, PaperSize paper);  // atomic

}  // namespace fabricqa
