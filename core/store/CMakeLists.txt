fabricqa_add_library(store
  SOURCES results_store.cpp sqlite_db.cpp
  DEPS fabricqa::common PRIVATE_DEPS PkgConfig::SQLITE3)
