fabricqa_add_library(report
  SOURCES csv_report.cpp pdf_report.cpp repeatability.cpp result_fields.cpp
  DEPS fabricqa::common fabricqa::store fabricqa::grade fabricqa::wrinkle opencv_core opencv_imgproc opencv_imgcodecs)
