fabricqa_add_library(jobs SOURCES job.cpp job_queue.cpp DEPS fabricqa::common)
