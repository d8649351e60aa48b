#pragma once
// The CSV export: one row per graded specimen, a fixed and documented column order (docs/csv.md),
// units in the column names, UTF-8, RFC 4180 quoting. Labs load it into spreadsheets and LIMS,
// so columns are only ever appended, never renamed or reordered.
#include <string>
#include <vector>

#include "core/store/records.h"

namespace fabricqa {

struct CsvColumn {
  std::string name;
  std::string description;  // with the unit
};

// One CSV field, quoted (RFC 4180) only when it holds a comma, a quote or a line break.
std::string CsvQuote(const std::string& field);

const std::vector<CsvColumn>& ResultCsvColumns();
std::vector<std::string> ResultCsvRow(const ResultRow& row);
std::string ResultsCsv(const std::vector<ResultRow>& rows);  // header + rows, CRLF line ends
void WriteResultsCsv(const std::string& path, const std::vector<ResultRow>& rows);  // atomic

// RFC 4180 parsing, for tests and for importing ratings.
std::vector<std::vector<std::string>> ParseCsv(const std::string& text);

}  // namespace fabricqa
