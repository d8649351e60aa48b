#include "core/grade/feature_table.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cell += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  cells.push_back(cell);
  for (auto& c : cells) {
    const auto b = c.find_first_not_of(" \t");
    const auto e = c.find_last_not_of(" \t");
    c = b == std::string::npos ? std::string() : c.substr(b, e - b + 1);
  }
  return cells;
}

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string FormatValue(double v) {
  std::ostringstream out;
  out << std::setprecision(9) << v;
  return out.str();
}

std::string HeaderLine(const std::vector<std::string>& feature_names) {
  std::string line = "specimen,grade,texture";
  for (const auto& n : feature_names) line += "," + CsvCell(n);
  return line;
}

}  // namespace

std::vector<double> FeatureTable::Grades(GradeScale scale) const {
  std::vector<double> grades;
  grades.reserve(grade_labels.size());
  for (std::size_t i = 0; i < grade_labels.size(); ++i) {
    try {
      grades.push_back(ParseGrade(scale, grade_labels[i]));
    } catch (const Error& e) {
      ThrowBadInput((source.empty() ? std::string("feature table") : "'" + source + "'") + ", specimen '" +
                    specimen_ids[i] + "': " + e.what());
    }
  }
  return grades;
}

FeatureTable FeatureTable::Select(const std::vector<std::string>& names) const {
  std::vector<std::size_t> columns;
  for (const auto& n : names) {
    std::size_t k = 0;
    while (k < feature_names.size() && feature_names[k] != n) ++k;
    if (k == feature_names.size()) {
      std::string have;
      for (const auto& f : feature_names) have += (have.empty() ? "" : ", ") + f;
      ThrowUsage("feature '" + n + "' is not in " + (source.empty() ? "the feature table" : "'" + source + "'") +
                 " (it has: " + have + ")");
    }
    columns.push_back(k);
  }
  FeatureTable out = *this;
  out.feature_names = names;
  for (auto& row : out.values) {
    std::vector<double> picked;
    for (std::size_t k : columns) picked.push_back(row[k]);
    row = std::move(picked);
  }
  return out;
}

FeatureTable FeatureTable::Subset(const std::vector<int>& rows) const {
  FeatureTable out;
  out.feature_names = feature_names;
  out.source = source;
  for (int r : rows) {
    const auto i = static_cast<std::size_t>(r);
    out.specimen_ids.push_back(specimen_ids[i]);
    out.textures.push_back(textures[i]);
    out.grade_labels.push_back(grade_labels[i]);
    out.values.push_back(values[i]);
  }
  return out;
}

FeatureTable ReadFeatureTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowBadInput("cannot read feature table '" + path + "' (missing or unreadable)");
  FeatureTable table;
  table.source = path;
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  int specimen_col = -1, grade_col = -1, texture_col = -1;
  std::vector<int> feature_cols;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (header.empty()) {
      header = cells;
      for (int k = 0; k < static_cast<int>(cells.size()); ++k) {
        if (cells[k] == "specimen") specimen_col = k;
        else if (cells[k] == "grade") grade_col = k;
        else if (cells[k] == "texture") texture_col = k;
        else {
          feature_cols.push_back(k);
          table.feature_names.push_back(cells[k]);
        }
      }
      if (grade_col < 0) ThrowBadInput("feature table '" + path + "': the header has no 'grade' column");
      if (feature_cols.empty()) ThrowBadInput("feature table '" + path + "': the header names no feature column");
      continue;
    }
    if (cells.size() != header.size()) {
      ThrowBadInput("feature table '" + path + "' line " + std::to_string(line_no) + ": " +
                    std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    }
    table.specimen_ids.push_back(specimen_col >= 0 ? cells[specimen_col] : "row" + std::to_string(line_no));
    table.grade_labels.push_back(cells[grade_col]);
    table.textures.push_back(texture_col >= 0 ? cells[texture_col] : "");
    std::vector<double> row;
    for (std::size_t f = 0; f < feature_cols.size(); ++f) {
      const std::string& cell = cells[feature_cols[f]];
      double v = 0;
      std::size_t used = 0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cell.size() || !std::isfinite(v)) {
        ThrowBadInput("feature table '" + path + "' line " + std::to_string(line_no) + ": '" + cell +
                      "' is not a finite number (feature '" + table.feature_names[f] + "')");
      }
      row.push_back(v);
    }
    table.values.push_back(std::move(row));
  }
  if (header.empty()) ThrowBadInput("feature table '" + path + "' is empty");
  return table;
}

std::string FeatureTableCsv(const FeatureTable& table) {
  std::string out = HeaderLine(table.feature_names) + "\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    out += CsvCell(table.specimen_ids[i]) + "," + CsvCell(table.grade_labels[i]) + "," + CsvCell(table.textures[i]);
    for (double v : table.values[i]) out += "," + FormatValue(v);
    out += "\n";
  }
  return out;
}

void WriteFeatureTable(const std::string& path, const FeatureTable& table) {
  WriteFileAtomically(path, FeatureTableCsv(table));
}

void AppendFeatureRow(const std::string& path, const std::vector<std::string>& feature_names,
                      const std::string& specimen, const std::string& grade, const std::string& texture,
                      const std::vector<double>& values) {
  FeatureTable table;
  std::vector<double> row = values;
  if (std::filesystem::exists(path)) {
    table = ReadFeatureTable(path);
    if (table.feature_names != feature_names) {
      // A table started by an older version lacks the features added since (e.g. the fuzz
      // features): the row keeps the file's columns, so the lab's training set stays usable.
      row.clear();
      for (const std::string& name : table.feature_names) {
        const auto it = std::find(feature_names.begin(), feature_names.end(), name);
        if (it == feature_names.end()) {
          ThrowBadInput("feature table '" + path + "' has a column '" + name +
                        "' that this measurement does not write; append to a new file");
        }
        row.push_back(values[static_cast<std::size_t>(it - feature_names.begin())]);
      }
    }
  } else {
    table.feature_names = feature_names;
  }
  table.specimen_ids.push_back(specimen);
  table.grade_labels.push_back(grade);
  table.textures.push_back(texture);
  table.values.push_back(row);
  WriteFeatureTable(path, table);  // rewritten atomically: a crash never leaves half a row
}

}  // namespace fabricqa
