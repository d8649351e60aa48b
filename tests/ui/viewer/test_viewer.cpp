// The 3D viewer under a real X server (xvfb-run): VTK needs GLX, so the xcb platform, never
// offscreen. Render baselines, picking, cross-section, linked cameras, screenshot, export.
#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>
#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkMapper.h>
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkPointData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/surface/height_map.h"
#include "tests/ui/viewer/viewer_test_scenes.h"
#include "ui/viewer/profile_chart.h"
#include "ui/viewer/specimen_folder.h"
#include "ui/viewer/surface_mesh.h"
#include "ui/viewer/surface_probe.h"
#include "ui/viewer/surface_viewer.h"
#include "ui/viewer/vtk_opengl_widget.h"

using namespace fabricqa;
using namespace fabricqa::ui;

namespace {

const QSize kViewSize(640, 480);
const QSize kBaselineSize(400, 300);
// vtkImageDifference's thresholded error per pixel. Identical renders give 0; a 2 % change in
// exaggeration gives several units; llvmpipe revisions move single edge pixels only.
constexpr double kBaselineThreshold = 0.5;

QString BaselineDir() { return QStringLiteral(FABRICQA_SOURCE_DIR "/tests/ui/viewer/baselines"); }
QString ArtifactDir() {
  const QString dir = QStringLiteral(FABRICQA_BINARY_DIR "/tests/viewer_artifacts");
  QDir().mkpath(dir);
  return dir;
}

vtkSmartPointer<vtkImageData> ToVtk(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(rgb.width(), rgb.height(), 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < rgb.height(); ++y) {
    std::copy_n(rgb.constScanLine(rgb.height() - 1 - y), 3 * rgb.width(), out + size_t{3} * rgb.width() * y);
  }
  return data;
}

void WritePng(vtkImageData* image, const QString& path) {
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputData(image);
  writer->SetFileName(path.toStdString().c_str());
  writer->Write();
}

// Compares with baselines/<name>.png; a missing baseline is written there and fails the test
// (look at it, then commit it). On a mismatch the actual and difference images stay in the
// build tree.
void CompareWithBaseline(const QImage& actual, const QString& name) {
  const QString baseline = BaselineDir() + "/" + name + ".png";
  vtkSmartPointer<vtkImageData> image = ToVtk(actual);
  if (!QFileInfo::exists(baseline)) {
    QDir().mkpath(BaselineDir());
    WritePng(image, baseline);
    WritePng(image, ArtifactDir() + "/" + name + "_actual.png");
    QFAIL(qPrintable("no baseline " + baseline + ": wrote the current image there; review and commit it"));
  }
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(baseline.toStdString().c_str());
  reader->Update();
  int expected_dims[3], actual_dims[3];
  reader->GetOutput()->GetDimensions(expected_dims);
  image->GetDimensions(actual_dims);
  auto difference = vtkSmartPointer<vtkImageDifference>::New();
  difference->SetInputData(image);
  difference->SetImageConnection(reader->GetOutputPort());
  difference->AllowShiftOn();
  difference->Update();
  const double error = difference->GetThresholdedError();
  const bool same_size = expected_dims[0] == actual_dims[0] && expected_dims[1] == actual_dims[1];
  if (!same_size || !(error <= kBaselineThreshold)) {
    WritePng(image, ArtifactDir() + "/" + name + "_actual.png");
    if (same_size) {
      WritePng(difference->GetOutput(), ArtifactDir() + "/" + name + "_diff.png");
    }
    QFAIL(qPrintable(QStringLiteral("%1 differs from its baseline: thresholded error %2 > %3 "
                                    "(images in %4)")
                         .arg(name).arg(error).arg(kBaselineThreshold).arg(ArtifactDir())));
  }
  qInfo("%s: thresholded error %.4f", qPrintable(name), error);
}

void Drag(QWidget* widget, Qt::MouseButton button, QPointF from, QPointF to, int steps = 10) {
  QTest::mousePress(widget, button, Qt::NoModifier, from.toPoint());
  for (int i = 1; i <= steps; ++i) {
    const QPointF p = from + (to - from) * (static_cast<double>(i) / steps);
    QMouseEvent move(QEvent::MouseMove, p, widget->mapToGlobal(p), Qt::NoButton, button, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
  }
  QTest::mouseRelease(widget, button, Qt::NoModifier, to.toPoint());
}

void Hover(QWidget* widget, QPointF at) {
  QMouseEvent move(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(widget, &move);
}


vtkIdType CellsOf(vtkActor* actor) {
  auto* mesh = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  return mesh != nullptr ? mesh->GetNumberOfPolys() + mesh->GetNumberOfLines() : 0;
}
vtkIdType CellsOf(const std::vector<vtkActor*>& actors) {
  vtkIdType cells = 0;
  for (vtkActor* actor : actors) cells += CellsOf(actor);
  return cells;
}
bool AllVisible(const std::vector<vtkActor*>& actors) {
  return !actors.empty() && std::all_of(actors.begin(), actors.end(), [](vtkActor* a) { return a->GetVisibility() != 0; });
}
void UnionBounds(const std::vector<vtkActor*>& actors, double bounds[6]) {
  for (int k = 0; k < 3; ++k) bounds[2 * k] = 1e300, bounds[2 * k + 1] = -1e300;
  for (vtkActor* actor : actors) {
    double b[6];
    actor->GetBounds(b);
    for (int k = 0; k < 3; ++k) {
      bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
    }
  }
}

// A graded specimen's folder as core/pipeline writes it, reduced to what the viewer reads: a
// flat 200 x 150 map at 0.2 mm with one ridge along row 30 and one 1 mm pill around (100, 100).
constexpr float kPillHeightMm = 0.8f;
HeightMap SyntheticResultMap() {
  HeightMap map;
  map.spacing_mm = 0.2;
  map.origin_mm = {10.0, 5.0};
  map.height_mm = cv::Mat(150, 200, CV_32FC1, cv::Scalar(0.0f));
  map.height_mm(cv::Rect(95, 95, 11, 11)).setTo(kPillHeightMm);
  map.height_mm(cv::Rect(0, 28, 200, 5)).setTo(0.3f);
  map.height_mm(cv::Rect(0, 140, 200, 10)).setTo(std::nanf(""));  // unknown strip: boundary at row 139
  return map;
}

Json PointJson(double x, double y) { return Json(std::vector<double>{x, y}); }

void WriteSyntheticResultFolder(const QString& dir, bool pills_with_heights) {
  const HeightMap map = SyntheticResultMap();
  WriteHeightMap((dir + "/height.pfm").toStdString(), (dir + "/height.json").toStdString(), map);
  Json overlays = Json::MakeObject();
  overlays["height_map"]["size"] = std::vector<int>{200, 150};
  Json ridge = Json::MakeObject();
  ridge["type"] = "ridge";
  Json points = Json::MakeArray();
  for (int c = 20; c <= 180; c += 40) points.PushBack(Json(std::vector<double>{double(c), 30.0, 0.3}));
  ridge["points"] = points;
  Json lines = Json::MakeArray();
  lines.PushBack(ridge);
  overlays["wrinkles"]["polylines"] = lines;
  Json square = Json::MakeArray();
  for (const auto& [x, y] : {std::pair{94.5, 94.5}, {105.5, 94.5}, {105.5, 105.5}, {94.5, 105.5}}) {
    square.PushBack(PointJson(x, y));
  }
  Json fuzz_outline = Json::MakeArray();
  for (const auto& [x, y] : {std::pair{10.0, 60.0}, {14.0, 60.0}, {14.0, 64.0}}) fuzz_outline.PushBack(PointJson(x, y));
  Json outlines = Json::MakeArray();
  Json fuzz = Json::MakeObject();
  fuzz["kind"] = "fuzz";
  fuzz["polygon_px"] = fuzz_outline;
  outlines.PushBack(fuzz);
  Json pill_outline = Json::MakeObject();
  pill_outline["kind"] = "pill";
  pill_outline["polygon_px"] = square;
  outlines.PushBack(pill_outline);
  overlays["pilling"]["outlines"] = outlines;
  overlays["pilling"]["reference_height_mm"] = 0.25;
  Json grid_rows = Json::MakeArray();
  for (int r = 0; r < 4; ++r) grid_rows.PushBack(Json(std::vector<double>{0.0, 0.0, 0.0, 0.0, 0.0}));
  overlays["pilling"]["leveling_grid"]["step_px"] = 49.75;
  overlays["pilling"]["leveling_grid"]["rows"] = 4;
  overlays["pilling"]["leveling_grid"]["cols"] = 5;
  overlays["pilling"]["leveling_grid"]["height_mm"] = grid_rows;
  Json result = Json::MakeObject();
  Json listed = Json::MakeObject();
  listed["map_px"] = std::vector<double>{100.0, 100.0};
  listed["height_mm"] = kPillHeightMm;
  Json pills = Json::MakeArray();
  pills.PushBack(listed);
  result["pills"] = pills;
  if (pills_with_heights) {
    Json pill = Json::MakeObject();
    pill["id"] = 1;
    pill["map_px"] = std::vector<double>{100.0, 100.0};
    pill["height_mm"] = kPillHeightMm;
    pill["outline_px"] = square;
    Json viewer_pills = Json::MakeArray();
    viewer_pills.PushBack(pill);
    overlays["pills"] = viewer_pills;
    Json boundary = Json::MakeArray();
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {199.0, 0.0}, {199.0, 139.0}, {0.0, 139.0}}) boundary.PushBack(PointJson(x, y));
    overlays["specimen"]["boundary_px"] = boundary;
  }
  WriteFileAtomically((dir + "/overlays.json").toStdString(), overlays.Dump());
  WriteFileAtomically((dir + "/result.json").toStdString(), result.Dump());
  QDir(dir).mkpath("images");
  cv::Mat photo(150, 200, CV_8UC3, cv::Scalar(40, 160, 220));
  WriteImageAtomically((dir + "/images/surface_photo.jpg").toStdString(), photo);
}

}  // namespace

class TestViewer : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<SurfaceViewer> makeViewer(HeightMap map, bool settle = true, ViewerOptions options = {}) {
    auto viewer = std::make_unique<SurfaceViewer>(nullptr, options);
    viewer->profileChart()->hide();
    viewer->resize(kViewSize + QSize(0, 80));
    viewer->show();
    if (!QTest::qWaitForWindowExposed(viewer.get())) {
      qWarning("viewer window not exposed");
    }
    viewer->view()->setFixedSize(kViewSize);
    viewer->setHeightMap(std::move(map));
    if (settle) QTest::qWait(50);
    return viewer;
  }

 private slots:
  void meshHasTrianglesOnlyWhereCornersAreKnown() {
    HeightMap map = testing::SineSurface(5, 4, 0.5, 1.0, 4.0);
    vtkSmartPointer<vtkPolyData> full = BuildSurfaceMesh(map, 1, false);
    QCOMPARE(full->GetNumberOfPoints(), vtkIdType{20});
    QCOMPARE(full->GetNumberOfPolys(), vtkIdType{2 * 4 * 3});
    map.height_mm.at<float>(1, 1) = NAN;  // six triangles touch an interior sample
    QCOMPARE(BuildSurfaceMesh(map, 1, false)->GetNumberOfPolys(), vtkIdType{24 - 6});
    // Stride 2 keeps the last row and column: columns 0 2 4, rows 0 2 3.
    HeightMap big = testing::SineSurface(5, 4, 0.5, 1.0, 4.0);
    QCOMPARE(BuildSurfaceMesh(big, 2, false)->GetNumberOfPoints(), vtkIdType{9});
    // A flat map's normals point up (+z), i.e. towards the cameras.
    HeightMap flat = testing::SineSurface(4, 4, 1.0, 0.0, 1.0);
    vtkSmartPointer<vtkPolyData> mesh = BuildSurfaceMesh(flat, 1, false);
    double normal[3];
    mesh->GetPointData()->GetNormals()->GetTuple(5, normal);
    QVERIFY(std::abs(normal[2] - 1.0) < 1e-6);
    // Triangle budget -> stride.
    HeightMap reference;
    reference.height_mm = cv::Mat(1700, 2500, CV_32FC1, cv::Scalar(0));
    const int stride = StrideForTriangleBudget(reference, 200'000);
    QVERIFY(stride >= 6 && stride <= 7);
  }

  // The still mesh in bands: together exactly the single mesh, border rows shared with
  // identical positions, normals and heights (no crack, no lighting seam), holes included.
  void meshTilesPartitionTheSingleMesh() {
    HeightMap map = testing::FabricSurface(301, 203, 0.2);
    map.height_mm(cv::Rect(40, 60, 30, 25)).setTo(NAN);
    map.height_mm.row(101).setTo(NAN);
    const int stride = 2;
    vtkSmartPointer<vtkPolyData> full = BuildSurfaceMesh(map, stride, true);
    const std::vector<vtkSmartPointer<vtkPolyData>> tiles = BuildSurfaceMeshTiles(map, stride, true, 5'000);
    QVERIFY2(tiles.size() >= 5, qPrintable(QString::number(tiles.size())));
    const vtkIdType nx = 151;  // columns 0, 2, ..., 300
    vtkIdType triangles = 0, first_row = 0;
    for (size_t t = 0; t < tiles.size(); ++t) {
      vtkPolyData* tile = tiles[t];
      QVERIFY(tile->GetNumberOfPolys() <= 5'000 + 2 * (nx - 1));
      triangles += tile->GetNumberOfPolys();
      QCOMPARE(tile->GetNumberOfPoints() % nx, vtkIdType{0});
      for (vtkIdType p = 0; p < tile->GetNumberOfPoints(); ++p) {
        const vtkIdType q = first_row * nx + p;
        double a[3], b[3];
        tile->GetPoint(p, a);
        full->GetPoint(q, b);
        QVERIFY(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
        tile->GetPointData()->GetNormals()->GetTuple(p, a);
        full->GetPointData()->GetNormals()->GetTuple(q, b);
        QVERIFY2(a[0] == b[0] && a[1] == b[1] && a[2] == b[2], qPrintable(QString("tile %1 point %2").arg(t).arg(p)));
        QCOMPARE(tile->GetPointData()->GetScalars()->GetTuple1(p), full->GetPointData()->GetScalars()->GetTuple1(q));
        QCOMPARE(tile->GetPointData()->GetTCoords()->GetTuple2(p)[1], full->GetPointData()->GetTCoords()->GetTuple2(q)[1]);
      }
      first_row += tile->GetNumberOfPoints() / nx - 1;  // the last row is the next band's first
    }
    QCOMPARE(first_row, vtkIdType{102 - 1});  // rows 0, 2, ..., 202
    QCOMPARE(triangles, full->GetNumberOfPolys());
    QCOMPARE(BuildSurfaceMeshTiles(map, stride, false, 10'000'000).size(), size_t{1});
  }

  // A screenshot right after loading does not wait for the tiles: it shows all of them.
  void screenshotDuringLoadingShowsTheWholeStillMesh() {
    ViewerOptions options;
    options.max_tile_triangles = 60'000;
    const HeightMap map = testing::FabricSurface(600, 400, 0.2);
    auto viewer = makeViewer(map, false, options);
    SurfaceScene& scene = viewer->scene();
    QVERIFY(scene.pendingStillTiles() > 1);
    const QImage image = viewer->renderImage(QSize(200, 150));
    QCOMPARE(image.size(), QSize(200, 150));
    QCOMPARE(scene.pendingStillTiles(), 0);
    QCOMPARE(CellsOf(scene.surfaceActors()), vtkIdType{BuildSurfaceMesh(map, 1, false)->GetNumberOfPolys()});
  }

  // Loading puts the still mesh on screen one tile per frame, each in place of the coarse band
  // cut at its rows: every frame shows the whole surface once, with more detail each time.
  void stillTilesReplaceTheCoarseBandsOnePerFrame() {
    ViewerOptions options;
    options.max_tile_triangles = 60'000;
    const HeightMap map = testing::FabricSurface(600, 400, 0.2);
    auto viewer = makeViewer(map, false, options);
    SurfaceScene& scene = viewer->scene();
    const int tiles = scene.stillTileCount();
    QVERIFY2(tiles >= 7, qPrintable(QString::number(tiles)));
    struct Frame {
      bool moving;
      int pending;
      vtkIdType cells;
      double bounds[6];
    };
    // What each render draws, taken as it starts (the viewer reacts to the finished frame).
    struct Recorder {
      SurfaceScene* scene;
      std::vector<Frame> frames;
      void onStart(vtkObject*, unsigned long, void*) {
        Frame frame{scene->interactive(), scene->pendingStillTiles(), CellsOf(scene->surfaceActors()), {}};
        UnionBounds(scene->surfaceActors(), frame.bounds);
        frames.push_back(frame);
      }
    } recorder{&scene, {}};
    const unsigned long observer =
        viewer->view()->renderWindow()->AddObserver(vtkCommand::StartEvent, &recorder, &Recorder::onStart);
    const std::vector<Frame>& frames = recorder.frames;
    QTRY_VERIFY_WITH_TIMEOUT(!frames.empty() && frames.back().pending == 0, 10000);
    viewer->view()->renderWindow()->RemoveObserver(observer);
    QVERIFY2(frames.size() >= size_t(tiles) + 1, qPrintable(QString::number(frames.size())));
    QCOMPARE(frames.front().pending, tiles);  // the first image: the coarse bands alone
    const vtkIdType full = BuildSurfaceMesh(map, 1, false)->GetNumberOfPolys();
    QVERIFY(frames.front().cells * 4 < full);
    for (size_t i = 0; i < frames.size(); ++i) {
      const Frame& f = frames[i];
      QVERIFY(!f.moving);
      for (int k = 0; k < 4; ++k) {
        QVERIFY2(std::abs(f.bounds[k] - frames.back().bounds[k]) < 1e-3, qPrintable(QString("frame %1").arg(i)));
      }
      if (i > 0) {
        // At most one tile per frame (a repaint of the window may come without one), never a
        // tile together with its band.
        QVERIFY(frames[i - 1].pending - f.pending == 0 || frames[i - 1].pending - f.pending == 1);
        QVERIFY(f.cells >= frames[i - 1].cells);
      }
    }
    QCOMPARE(frames.back().cells, full);
    QCOMPARE(int(scene.surfaceActors().size()), tiles);
    QVERIFY(AllVisible(scene.surfaceActors()));
  }

  void probeSamplesTheFullResolutionMap() {
    const HeightMap map = testing::SineSurface(400, 200, 0.1, 1.0, 10.0);
    QVERIFY(std::abs(SampleHeightAtPlane(map, {2.5, 5.0}) - 1.0) < 1e-6);
    const auto hit = IntersectRay(map, ComputeHeightRange(map), {7.5, 3.0, 50.0}, {0.0, 0.0, -1.0});
    QVERIFY(hit.has_value());
    QVERIFY(std::abs(hit->height_mm + 1.0) < 1e-4);
    const HeightProfile profile = SampleProfile(map, {0.0, 10.0}, {39.9, 10.0});
    QVERIFY(std::abs(profile.amplitude_mm - 2.0) < 0.01);
  }

  void rotatingChangesTheCameraAndUsesTheCoarseMesh() {
    auto viewer = makeViewer(testing::FabricSurface(1200, 800, 0.1));
    QVERIFY(viewer->scene().interactiveStride() >= viewer->scene().stillStride());
    vtkCamera* camera = viewer->scene().renderer()->GetActiveCamera();
    const cv::Vec3d before(camera->GetPosition());
    QWidget* view = viewer->view();
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, QPoint(320, 240));
    for (int i = 1; i <= 8; ++i) {
      const QPointF p(320 + 15 * i, 240 + 4 * i);
      QMouseEvent move(QEvent::MouseMove, p, view->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(view, &move);
    }
    QVERIFY(viewer->scene().interactive());
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, QPoint(440, 272));
    const cv::Vec3d after(camera->GetPosition());
    QVERIFY2(cv::norm(after - before) > 1.0, "a left drag must rotate the camera");
    QTRY_VERIFY_WITH_TIMEOUT(!viewer->scene().interactive(), 2000);
  }

  void pickReturnsTheKnownHeight() {
    // Crest of the sine at u = 5 mm: h = 1 mm.
    auto viewer = makeViewer(testing::SineSurface(600, 400, 0.1, 1.0, 20.0));
    for (CameraPreset preset : {CameraPreset::kTop, CameraPreset::kOblique}) {
      viewer->applyPreset(preset);
      QTest::qWait(20);
      const cv::Vec3d target(5.0, 20.0, 1.0);
      const QPointF at = viewer->viewPosition(target);
      Hover(viewer->view(), at);
      const auto& hit = viewer->lastHover();
      QVERIFY2(hit.has_value(), "the cursor is on the surface");
      const double du = hit->uv_mm.x - target[0], dv = hit->uv_mm.y - target[1];
      QVERIFY2(std::hypot(du, dv) < 0.3, qPrintable(QString("picked %1, %2").arg(hit->uv_mm.x).arg(hit->uv_mm.y)));
      QVERIFY2(std::abs(hit->height_mm - 1.0) < 0.01, qPrintable(QString("h %1").arg(hit->height_mm)));
      const double expected = std::sin(2 * testing::kPi * hit->uv_mm.x / 20.0);
      QVERIFY(std::abs(hit->height_mm - expected) < 1e-3);
    }
  }

  void crossSectionOfASineMatchesTheSine() {
    const double amplitude = 1.0, wavelength = 20.0;
    auto viewer = makeViewer(testing::SineSurface(600, 400, 0.1, amplitude, wavelength));
    viewer->applyPreset(CameraPreset::kTop);
    viewer->setCrossSectionMode(true);
    QSignalSpy changed(viewer.get(), &SurfaceViewer::profileChanged);
    const QPointF from = viewer->viewPosition({3.0, 20.0, 0.0});
    const QPointF to = viewer->viewPosition({57.0, 20.0, 0.0});
    Drag(viewer->view(), Qt::LeftButton, from, to);
    QCOMPARE(changed.count(), 1);
    const HeightProfile& profile = viewer->crossSection();
    QVERIFY(profile.known_samples > 400);
    const cv::Point2d direction = profile.end_uv_mm - profile.start_uv_mm;
    const double length = cv::norm(direction);
    double worst = 0.0;
    for (size_t i = 0; i < profile.distance_mm.size(); ++i) {
      const double u = profile.start_uv_mm.x + direction.x * profile.distance_mm[i] / length;
      worst = std::max(worst, std::abs(profile.height_mm[i] - amplitude * std::sin(2 * testing::kPi * u / wavelength)));
    }
    QVERIFY2(worst < 0.02 * amplitude, qPrintable(QString("worst deviation %1 mm").arg(worst)));
    QVERIFY2(std::abs(profile.amplitude_mm - 2 * amplitude) < 0.02 * 2 * amplitude,
             qPrintable(QString("amplitude %1 mm").arg(profile.amplitude_mm)));
    QCOMPARE(viewer->profileChart()->profile().known_samples, profile.known_samples);
    // For people: the profile plot, kept beside the baseline artifacts.
    QVERIFY(viewer->profileChart()->isVisible());
    viewer->profileChart()->resize(480, 320);
    viewer->profileChart()->grab().save(ArtifactDir() + "/sine_profile.png");
    // Rotation is off while the tool is on.
    vtkCamera* camera = viewer->scene().renderer()->GetActiveCamera();
    const cv::Vec3d before(camera->GetPosition());
    Drag(viewer->view(), Qt::LeftButton, from, to);
    QVERIFY(cv::norm(cv::Vec3d(camera->GetPosition()) - before) < 1e-9);
  }

  void linkedCamerasFollowEachOther() {
    auto left = makeViewer(testing::FabricSurface(300, 200, 0.2));
    auto right = makeViewer(testing::SineSurface(300, 200, 0.2, 0.5, 10.0));
    left->linkCamera(right.get());
    vtkCamera* a = left->scene().renderer()->GetActiveCamera();
    vtkCamera* b = right->scene().renderer()->GetActiveCamera();
    a->Azimuth(30.0);
    QVERIFY(cv::norm(cv::Vec3d(a->GetPosition()) - cv::Vec3d(b->GetPosition())) < 1e-9);
    b->Elevation(10.0);
    QVERIFY(cv::norm(cv::Vec3d(a->GetPosition()) - cv::Vec3d(b->GetPosition())) < 1e-9);
    left->unlinkCamera(right.get());
    a->Azimuth(10.0);
    QVERIFY(cv::norm(cv::Vec3d(a->GetPosition()) - cv::Vec3d(b->GetPosition())) > 1e-3);
  }

  // "Link views" on two viewers (two specimens side by side): they turn together, a third does not.
  void linkViewsJoinsEveryViewerWithItOn() {
    auto a = makeViewer(testing::FabricSurface(120, 80, 0.5));
    auto b = makeViewer(testing::FabricSurface(100, 90, 0.5));
    auto c = makeViewer(testing::FabricSurface(100, 90, 0.5));
    a->setLinkedWithOthers(true);
    b->setLinkedWithOthers(true);
    QVERIFY(a->linkedWithOthers() && b->linkedWithOthers() && !c->linkedWithOthers());
    vtkCamera* ca = a->scene().renderer()->GetActiveCamera();
    vtkCamera* cb = b->scene().renderer()->GetActiveCamera();
    vtkCamera* cc = c->scene().renderer()->GetActiveCamera();
    QVERIFY(cv::norm(cv::Vec3d(ca->GetPosition()) - cv::Vec3d(cb->GetPosition())) < 1e-9);
    const cv::Vec3d c_before(cc->GetPosition());
    cb->Azimuth(40.0);
    QVERIFY(cv::norm(cv::Vec3d(ca->GetPosition()) - cv::Vec3d(cb->GetPosition())) < 1e-9);
    QVERIFY(cv::norm(cv::Vec3d(cc->GetPosition()) - c_before) < 1e-9);
    a->setLinkedWithOthers(false);
    cb->Azimuth(30.0);
    QVERIFY(cv::norm(cv::Vec3d(ca->GetPosition()) - cv::Vec3d(cb->GetPosition())) > 1e-3);
  }

  void screenshotHasTheRequestedSize() {
    auto viewer = makeViewer(testing::FabricSurface(300, 200, 0.2));
    QTemporaryDir dir;
    const QString path = dir.filePath("shot.png");
    viewer->saveScreenshot(path, QSize(900, 500));
    const QImage image(path);
    QCOMPARE(image.size(), QSize(900, 500));
    // At the widget's size the off-screen image is what the widget shows.
    const QImage on_screen = viewer->view()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
    const QImage off_screen = viewer->renderImage(viewer->view()->deviceSize());
    QCOMPARE(off_screen.size(), on_screen.size());
    int same = 0, total = 0;
    for (int y = 0; y < on_screen.height(); y += 4) {
      for (int x = 0; x < on_screen.width(); x += 4, ++total) {
        const QColor a = on_screen.pixelColor(x, y), b = off_screen.pixelColor(x, y);
        same += std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) < 12;
      }
    }
    QVERIFY2(same > 0.97 * total, qPrintable(QString("%1 of %2 pixels agree").arg(same).arg(total)));
    // The surface (viridis: blue well below red+green for the yellows, green dominant for the
    // teals) covers a good part of the requested image.
    int coloured = 0;
    for (int y = 0; y < image.height(); y += 5)
      for (int x = 0; x < image.width(); x += 5) {
        const QColor c = image.pixelColor(x, y);
        coloured += std::abs(c.green() - c.red()) > 40 || std::abs(c.blue() - c.green()) > 40;
      }
    QVERIFY2(coloured > 0.1 * (image.width() / 5) * (image.height() / 5), qPrintable(QString::number(coloured)));
    QCOMPARE(viewer->view()->renderWindow()->GetSize()[0], viewer->view()->deviceSize().width());
  }

  void exportWritesEveryTriangle() {
    auto viewer = makeViewer(testing::FabricSurface(120, 80, 0.5));
    const vtkIdType triangles = BuildSurfaceMesh(viewer->scene().heightMap(), 1, false)->GetNumberOfPolys();
    QTemporaryDir dir;
    try {
      viewer->exportSurface(dir.filePath("s.ply"));
      viewer->exportSurface(dir.filePath("s.stl"));
      viewer->exportSurface(dir.filePath("s.obj"));
    } catch (const std::exception& error) {
      QFAIL(error.what());
    }
    for (const char* name : {"s.ply", "s.stl", "s.obj"}) {
      QVERIFY2(QFileInfo(dir.filePath(name)).size() > 1000, name);
    }
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(dir.filePath("s.ply").toStdString().c_str());
    ply->Update();
    QCOMPARE(ply->GetOutput()->GetNumberOfPolys(), triangles);
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(dir.filePath("s.stl").toStdString().c_str());
    stl->Update();
    QCOMPARE(stl->GetOutput()->GetNumberOfPolys(), triangles);
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(dir.filePath("s.obj").toStdString().c_str());
    obj->Update();
    QCOMPARE(obj->GetOutput()->GetNumberOfPolys(), triangles);
    QVERIFY_THROWS_EXCEPTION(fabricqa::Error, viewer->exportSurface(dir.filePath("s.xyz")));
  }

  // Baselines: no text (colour bar and axes off), fixed size, fixed camera presets.
  void baselineObliqueHeightColours() {
    auto viewer = makeViewer(testing::FabricSurface(600, 400, 0.2));
    viewer->setColorBarVisible(false);
    viewer->setAxesVisible(false);
    viewer->setExaggeration(8.0);
    viewer->applyPreset(CameraPreset::kOblique);
    CompareWithBaseline(viewer->renderImage(kBaselineSize), "oblique_height");
  }

  void baselineTopWithOverlays() {
    const HeightMap map = testing::FabricSurface(600, 400, 0.2);
    auto viewer = makeViewer(map);
    viewer->setOverlays(testing::FabricOverlays(map));
    viewer->setOverlayVisible(OverlayKind::kReferencePlane, false);
    viewer->setOverlayVisible(OverlayKind::kLeveling, false);
    viewer->setColorBarVisible(false);
    viewer->setAxesVisible(false);
    viewer->setExaggeration(8.0);
    viewer->setOrthographic(true);
    viewer->applyPreset(CameraPreset::kTop);
    CompareWithBaseline(viewer->renderImage(kBaselineSize), "top_overlays");
  }

  void baselineSideWithReferencePlane() {
    const HeightMap map = testing::FabricSurface(600, 400, 0.2);
    auto viewer = makeViewer(map);
    SurfaceOverlays overlays = testing::FabricOverlays(map);
    viewer->setOverlays(overlays);
    viewer->setOverlayVisible(OverlayKind::kRidges, false);
    viewer->setOverlayVisible(OverlayKind::kValleys, false);
    viewer->setColorBarVisible(false);
    viewer->setAxesVisible(false);
    viewer->setExaggeration(10.0);
    viewer->applyPreset(CameraPreset::kSide);
    viewer->scene().renderer()->GetActiveCamera()->Elevation(12.0);
    CompareWithBaseline(viewer->renderImage(kBaselineSize), "side_reference_plane");
  }

  // The comparison must be able to fail: a visibly flatter surface is over the threshold.
  void baselineComparisonSeesSmallChanges() {
    auto viewer = makeViewer(testing::FabricSurface(600, 400, 0.2));
    viewer->setColorBarVisible(false);
    viewer->setAxesVisible(false);
    viewer->setExaggeration(8.0);
    viewer->applyPreset(CameraPreset::kOblique);
    const vtkSmartPointer<vtkImageData> reference = ToVtk(viewer->renderImage(kBaselineSize));
    viewer->setExaggeration(5.0);
    const vtkSmartPointer<vtkImageData> changed = ToVtk(viewer->renderImage(kBaselineSize));
    auto difference = vtkSmartPointer<vtkImageDifference>::New();
    difference->SetInputData(changed);
    difference->SetImageData(reference);
    difference->AllowShiftOn();
    difference->Update();
    QVERIFY2(difference->GetThresholdedError() > kBaselineThreshold,
             qPrintable(QString::number(difference->GetThresholdedError())));
    qInfo("exaggeration 8 -> 5: thresholded error %.3f, error %.3f", difference->GetThresholdedError(),
          difference->GetError());
  }

  void hoveringAPillHighlightsIt() {
    const HeightMap map = testing::FabricSurface(600, 400, 0.2);
    auto viewer = makeViewer(map);
    const SurfaceOverlays overlays = testing::FabricOverlays(map);
    viewer->setOverlays(overlays);
    viewer->applyPreset(CameraPreset::kTop);
    const PillOverlay& pill = overlays.pills[1];
    const cv::Point2d uv = map.PlanePoint(pill.centre_px.x, pill.centre_px.y);
    Hover(viewer->view(), viewer->viewPosition({uv.x, uv.y, SampleHeightAtPlane(map, uv)}));
    QCOMPARE(viewer->scene().hoveredPill(), 1);
    Hover(viewer->view(), viewer->viewPosition({map.PlanePoint(10, 390).x, map.PlanePoint(10, 390).y, 0.0}));
    QCOMPARE(viewer->scene().hoveredPill(), -1);
  }

  // Level of detail: right after loading and while the camera turns the coarse mesh is on
  // screen, at rest the full one; both cover the same surface.
  void levelOfDetailShowsTheCoarseMeshOnlyWhileMoving() {
    const HeightMap map = testing::FabricSurface(600, 400, 0.2);
    auto viewer = makeViewer(map, false);
    SurfaceScene& scene = viewer->scene();
    QCOMPARE(scene.stillStride(), 1);
    QCOMPARE(scene.stillTriangles(), std::int64_t{BuildSurfaceMesh(map, 1, false)->GetNumberOfPolys()});
    QVERIFY2(scene.interactiveTriangles() * 4 < scene.stillTriangles(),
             qPrintable(QString("%1 vs %2").arg(scene.interactiveTriangles()).arg(scene.stillTriangles())));
    QVERIFY(scene.interactiveTriangles() <= scene.options().max_interactive_triangles);
    QVERIFY2(scene.stillTileCount() > 1 && scene.pendingStillTiles() == scene.stillTileCount(),
             "the first frame after loading shows the coarse mesh");
    QVERIFY(CellsOf(scene.surfaceActors()) * 4 < scene.stillTriangles());
    QTRY_VERIFY_WITH_TIMEOUT(scene.pendingStillTiles() == 0, 5000);
    QVERIFY(!scene.interactive());
    QVERIFY(AllVisible(scene.surfaceActors()));
    QCOMPARE(CellsOf(scene.surfaceActors()), vtkIdType{scene.stillTriangles()});
    QSignalSpy rendered(viewer->view(), &VtkOpenGLWidget::frameRendered);
    viewer->beginInteraction();
    viewer->render();
    QVERIFY(rendered.wait(2000));
    QCOMPARE(CellsOf(scene.surfaceActors()), vtkIdType{scene.interactiveTriangles()});
    double coarse[6], full[6];
    UnionBounds(scene.surfaceActors(), coarse);
    viewer->endInteraction();
    QTRY_VERIFY_WITH_TIMEOUT(!scene.interactive(), 2000);
    UnionBounds(scene.surfaceActors(), full);
    for (int k = 0; k < 4; ++k) QVERIFY(std::abs(coarse[k] - full[k]) < 1e-3);
    // A screenshot never shows the coarse mesh.
    viewer->beginInteraction();
    viewer->renderImage(QSize(200, 150));
    QVERIFY(!scene.interactive());
  }

  // Opening a graded specimen's folder: overlays at the coordinates the result gives, the pill
  // labelled with its height on hover, the photo as texture, loaded off the GUI thread.
  void overlaysComeFromTheResultFolder() {
    for (const bool pills_with_heights : {true, false}) {
      QTemporaryDir dir;
      WriteSyntheticResultFolder(dir.path(), pills_with_heights);
      auto viewer = makeViewer(testing::FabricSurface(60, 40, 0.5));
      QSignalSpy loaded(viewer.get(), &SurfaceViewer::specimenLoaded);
      QSignalSpy failed(viewer.get(), &SurfaceViewer::loadFailed);
      viewer->openSpecimenFolder(dir.path());
      QVERIFY(viewer->isLoading());
      QVERIFY(loaded.wait(10000));
      QCOMPARE(failed.count(), 0);
      const SurfaceScene& scene = viewer->scene();
      const HeightMap& map = scene.heightMap();
      QCOMPARE(map.cols(), 200);
      QVERIFY(std::abs(map.origin_mm.x - 10.0) < 1e-9);

      const SurfaceOverlays& overlays = scene.overlays();
      QCOMPARE(overlays.wrinkle_lines.size(), size_t{1});
      QVERIFY(overlays.wrinkle_lines[0].type == WrinkleLineType::kRidge);
      vtkActor* ridges = scene.overlayActor(OverlayKind::kRidges);
      QVERIFY(ridges->GetVisibility());
      QVERIFY(!scene.overlayActor(OverlayKind::kValleys)->GetVisibility());
      double b[6];
      ridges->GetBounds(b);
      QVERIFY2(std::abs(b[0] - WorldX(map, 20)) < 0.05 && std::abs(b[1] - WorldX(map, 180)) < 0.05,
               qPrintable(QString("ridge x %1..%2").arg(b[0]).arg(b[1])));
      QVERIFY2(std::abs(b[2] - WorldY(map, 30)) < 0.05 && std::abs(b[3] - WorldY(map, 30)) < 0.05,
               qPrintable(QString("ridge y %1..%2").arg(b[2]).arg(b[3])));
      QVERIFY(b[4] / scene.exaggeration() > 0.3 - 1e-3);  // draped on the ridge, lifted above it

      QCOMPARE(overlays.pills.size(), size_t{1});  // the fuzz outline is not a pill
      QVERIFY(std::abs(overlays.pills[0].height_mm - kPillHeightMm) < 1e-6);
      vtkActor* pills = scene.overlayActor(OverlayKind::kPills);
      QVERIFY(pills->GetVisibility());
      pills->GetBounds(b);
      QVERIFY(std::abs(b[0] - WorldX(map, 94.5)) < 0.05 && std::abs(b[1] - WorldX(map, 105.5)) < 0.05);
      QVERIFY(std::abs(b[3] - WorldY(map, 94.5)) < 0.05 && std::abs(b[2] - WorldY(map, 105.5)) < 0.05);

      QVERIFY(overlays.reference_plane.has_value());
      QVERIFY(overlays.reference_plane->above_leveling);
      QVERIFY(std::abs(overlays.reference_plane->height_mm - 0.25) < 1e-9);
      vtkActor* plane = scene.overlayActor(OverlayKind::kReferencePlane);
      QVERIFY(plane->GetVisibility());
      plane->GetBounds(b);
      QVERIFY2(std::abs(b[4] / scene.exaggeration() - 0.25) < 1e-3 && std::abs(b[5] / scene.exaggeration() - 0.25) < 1e-3,
               qPrintable(QString("plane z %1..%2").arg(b[4]).arg(b[5])));
      QVERIFY(scene.overlayActor(OverlayKind::kLeveling)->GetVisibility());

      // Written by the pipeline, or (older folders) traced from the known heights: both end
      // at the unknown strip below row 139.
      QVERIFY(overlays.boundary_px.size() >= 4);
      vtkActor* boundary = scene.overlayActor(OverlayKind::kBoundary);
      QVERIFY(boundary->GetVisibility());
      boundary->GetBounds(b);
      QVERIFY2(std::abs(b[2] - WorldY(map, 139)) < 0.05 && std::abs(b[3] - WorldY(map, 0)) < 0.05,
               qPrintable(QString("boundary y %1..%2").arg(b[2]).arg(b[3])));

      QVERIFY(scene.hasTexture());
      QVERIFY(scene.textured());

      viewer->applyPreset(CameraPreset::kTop);
      const cv::Point2d centre = map.PlanePoint(100, 100);
      Hover(viewer->view(), viewer->viewPosition({centre.x, centre.y, kPillHeightMm}));
      QCOMPARE(scene.hoveredPill(), 0);
      QVERIFY(scene.pillLabel()->GetVisibility());
      QVERIFY2(QString(scene.pillLabel()->GetInput()).contains("0.80 mm"), scene.pillLabel()->GetInput());
    }
  }

  void aFolderWithoutAHeightMapFailsVisibly() {
    QTemporaryDir dir;
    auto viewer = makeViewer(testing::FabricSurface(60, 40, 0.5));
    QSignalSpy failed(viewer.get(), &SurfaceViewer::loadFailed);
    viewer->openSpecimenFolder(dir.path());
    QVERIFY(failed.wait(10000));
    QVERIFY2(failed.at(0).at(0).toString().contains("height.pfm"), qPrintable(failed.at(0).at(0).toString()));
    QCOMPARE(viewer->scene().heightMap().cols(), 60);  // the surface shown before stays
  }
};

int main(int argc, char** argv) {
  // VTK renders through GLX (Debian builds it without EGL / OSMesa): xcb on a real or virtual
  // X server, never the offscreen platform.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") || qgetenv("QT_QPA_PLATFORM") == "offscreen") {
    qputenv("QT_QPA_PLATFORM", "xcb");
  }
  if (qEnvironmentVariableIsEmpty("DISPLAY")) {
    std::fprintf(stderr, "test_viewer needs an X display: run it under xvfb-run -a\n");
    return 1;
  }
  QTemporaryDir user_dirs;
  qputenv("XDG_CONFIG_HOME", (user_dirs.path() + "/config").toUtf8());
  qputenv("XDG_CACHE_HOME", (user_dirs.path() + "/cache").toUtf8());
  QSurfaceFormat::setDefaultFormat(VtkOpenGLWidget::defaultSurfaceFormat());
  QApplication app(argc, argv);
  TestViewer test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_viewer.moc"
