fabricqa_add_test(test_jobs SOURCES test_job_queue.cpp DEPS fabricqa::jobs LABELS tsan)
