# weave compare's scale-out run by real engines (README, "Scale-out"): the jobs of a tiny study
# under GNU parallel, under bash in order (a moving scene and a volume) and under a single-node
# Slurm cluster that the test starts on localhost (slurm_cluster.sh), each collected and
# compared with the in-process study
# (compare_reports.py). A missing engine is a skip (77) that says so, never a pass.
foreach(engine parallel faults kinds slurm optimize)
    add_test(NAME scaleout.${engine}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${engine}_test.sh $<TARGET_FILE:weave>)
    set_tests_properties(scaleout.${engine} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
# The cluster's daemons take loopback ports and run jobs on every core: alone.
set_tests_properties(scaleout.slurm PROPERTIES RUN_SERIAL TRUE)
