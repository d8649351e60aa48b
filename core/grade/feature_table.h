#pragma once
// Graded specimens as a table: what the grade classifier is trained and cross-validated on.
// CSV with a header row: `specimen,grade,texture,<feature>,<feature>,...` (texture optional);
// grades as the scale writes them ("4.5", "4-5", "F3").
#include <string>
#include <vector>

#include "core/grade/grade_scale.h"

namespace fabricqa {

struct FeatureTable {
  std::vector<std::string> feature_names;
  std::vector<std::string> specimen_ids;
  std::vector<std::string> textures;     // "" when the file has no texture column
  std::vector<std::string> grade_labels; // as written in the file
  std::vector<std::vector<double>> values;  // one row per specimen, feature_names order
  std::string source;                    // file it was read from

  std::size_t size() const { return values.size(); }
  // Grades parsed on a scale; throws Error(kBadInput) naming the row.
  std::vector<double> Grades(GradeScale scale) const;
  // The same specimens with only the named features, in that order. Throws Error(kUsage) for
  // a feature the table does not have.
  FeatureTable Select(const std::vector<std::string>& names) const;
  FeatureTable Subset(const std::vector<int>& rows) const;
};

// Throws Error(kBadInput) naming the file and line (missing columns, non-numeric values).
FeatureTable ReadFeatureTable(const std::string& path);
std::string FeatureTableCsv(const FeatureTable& table);
void WriteFeatureTable(const std::string& path, const FeatureTable& table);  // atomic
// Appends one row to a CSV file, writing the header first if the file does not exist. An existing
// file keeps its own feature columns (a table begun before features were added takes the row
// without them); throws Error(kBadInput) when it has a column that feature_names lacks.
void AppendFeatureRow(const std::string& path, const std::vector<std::string>& feature_names,
                      const std::string& specimen, const std::string& grade, const std::string& texture,
                      const std::vector<double>& values);

}  // namespace fabricqa
