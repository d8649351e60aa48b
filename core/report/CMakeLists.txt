fabricqa_add_library(report
  SOURCES csv_report.cpp pdf_report.cpp result_fields.cpp
  DEPS fabricqa::common fabricqa::store opencv_core opencv_imgproc opencv_imgcodecs)
