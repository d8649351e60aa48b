fabricqa_add_test(test_common
  SOURCES test_json.cpp test_pfm.cpp test_option_set.cpp test_atomic_file.cpp test_log.cpp test_pdf_document.cpp test_sha256.cpp test_process_memory.cpp
  DEPS fabricqa::common)
