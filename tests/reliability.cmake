# Reliability (issue 13): more refusals of bad inputs and faults, with the
# helpers of CMakeLists.txt (femxdem_hostile, expect_failure, hostile_dir).
