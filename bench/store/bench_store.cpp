// The history browser's read: ResultsStore::Query over N stored results (20 features and 2 grades
// each), beside the per-row pattern it replaced (one MeasurementsOfCapture read per row, which is
// what Query did per row before it read details in batches). CPU and wall time, best of 5; the
// database on tmpfs when there is one so the disk does not decide the numbers.
//   fabricqa-bench-store [rows=2000]
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

#include "core/store/results_store.h"

using namespace fabricqa;
namespace fs = std::filesystem;

namespace {

template <typename F>
std::pair<double, double> BestOf5(F&& run) {
  double best_cpu = 1e18, best_wall = 1e18;
  for (int r = 0; r < 5; ++r) {
    const auto w0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    run();
    best_cpu = std::min(best_cpu, 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    best_wall = std::min(best_wall, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
  }
  return {best_cpu, best_wall};
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::stoi(argv[1]) : 2000;
  std::error_code ec;
  const fs::path dir = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
  const std::string path = (dir / "fabricqa-bench-store.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(path + s, ec);
  {
    auto store = ResultsStore::Open(path);
    for (int i = 0; i < n; ++i) {
      SpecimenRecord s;
      s.code = "S" + std::to_string(i);
      s.lot = i % 2 ? "A" : "B";
      s.test_method = "AATCC TM124";
      CaptureRecord c;
      c.specimen_id = store->AddSpecimen(s);
      c.left_path = "/l.png";
      c.right_path = "/r.png";
      c.left_sha256 = std::string(64, 'a');
      c.right_sha256 = std::string(64, 'b');
      MeasurementRecord m;
      m.capture_id = store->AddCapture(c);
      m.software_version = "bench";
      m.valid_fraction = 0.9;
      m.result_json = "{}";
      for (int f = 0; f < 20; ++f) m.features["feature_" + std::to_string(f)] = f * 0.1;
      m.grades = {{0, "AATCC TM124", 3, 3.1, "m"}, {0, "ASTM D3512", 4, {}, "p"}};
      store->AddMeasurement(m);
    }
  }
  auto store = ResultsStore::Open(path, SqliteDb::Mode::kReadOnly);
  std::size_t rows = 0;
  const auto batched = BestOf5([&] { rows = store->Query({}).size(); });
  const auto per_row = BestOf5([&] {
    // The replaced pattern: the rows, then every row's details read on their own.
    ResultQuery ids_only;
    for (const ResultRow& row : store->Query(ids_only)) rows += store->MeasurementsOfCapture(row.capture.id).size();
  });
  std::printf("| rows | Query (batched details) cpu / wall ms | rows + per-row detail reads cpu / wall ms |\n");
  std::printf("|---:|---:|---:|\n");
  std::printf("| %d | %.1f / %.1f | %.1f / %.1f |\n", n, batched.first, batched.second, per_row.first, per_row.second);
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(path + s, ec);
  return rows > 0 ? 0 : 1;
}
