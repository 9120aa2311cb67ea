# `ctl farm` on a real single-node Slurm on loopback (farm_slurm_test.sh); skipped (exit 77)
# when slurm-wlm or munge is not installed — scripts/setup installs them.
add_test(NAME FarmSlurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm_slurm_test.sh $<TARGET_FILE:ctl> ${CMAKE_SOURCE_DIR})
# Mostly waiting on the scheduler (24 frames at 48 px): it runs beside other tests, and
# first (COST, its seconds in CI), so its waits overlap them rather than end the run.
set_tests_properties(FarmSlurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 COST 35)

# `ctl farm` without a scheduler: --dry-run, exit codes, and the GNU parallel command line run.
add_test(NAME FarmCli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm_cli_test.sh $<TARGET_FILE:ctl> ${CMAKE_SOURCE_DIR})
set_tests_properties(FarmCli PROPERTIES TIMEOUT 120 COST 14)
