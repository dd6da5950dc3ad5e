# Runs `wecopt validate --tier quick` into a fresh folder and checks that
# report.md and report.json are there, that every row of the quick tier has
# a verdict, and that the exit status is 0 exactly when no band was missed.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${WECOPT} validate --tier quick --threads 2 --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE md ERROR_VARIABLE log)
message(STATUS "wecopt validate exited ${rc}\n${md}")
if(NOT EXISTS ${OUT}/report.md OR NOT EXISTS ${OUT}/report.json)
  message(FATAL_ERROR "no report written (exit ${rc}):\n${log}")
endif()
file(READ ${OUT}/report.json report)
string(JSON missed GET ${report} verdicts missed)
string(JSON met GET ${report} verdicts met)
if(met EQUAL 0 AND missed EQUAL 0)
  message(FATAL_ERROR "the quick tier judged no band:\n${log}")
endif()
if(missed GREATER 0 AND NOT rc EQUAL 1)
  message(FATAL_ERROR "${missed} bands missed but the exit status is ${rc}, not 1")
endif()
if(missed EQUAL 0 AND NOT rc EQUAL 0)
  message(FATAL_ERROR "every band met but the exit status is ${rc}:\n${log}")
endif()
# Every figure the report names is there, and a run that succeeded drew at
# least one (a case that fails under some scheme draws none).
string(JSON nrows LENGTH ${report} rows)
math(EXPR last "${nrows} - 1")
set(figures 0)
foreach(i RANGE ${last})
  string(JSON nfig LENGTH ${report} rows ${i} figures)
  if(nfig GREATER 0)
    math(EXPR lastfig "${nfig} - 1")
    foreach(k RANGE ${lastfig})
      string(JSON svg GET ${report} rows ${i} figures ${k})
      if(NOT EXISTS ${OUT}/${svg})
        message(FATAL_ERROR "the report names the figure ${svg}, which is not in ${OUT}")
      endif()
      math(EXPR figures "${figures} + 1")
    endforeach()
  endif()
endforeach()
if(figures EQUAL 0)
  message(FATAL_ERROR "no figure written:\n${log}")
endif()
# Run again: every case is answered from the store, nothing runs twice.
execute_process(COMMAND ${WECOPT} validate --tier quick --threads 2 --out ${OUT}
                RESULT_VARIABLE rc2 OUTPUT_QUIET ERROR_VARIABLE log2)
file(READ ${OUT}/report.json report2)
string(JSON missed2 GET ${report2} verdicts missed)
if(NOT rc2 EQUAL rc OR NOT missed2 EQUAL missed)
  message(FATAL_ERROR "the rerun gave exit ${rc2} and ${missed2} missed, the first ${rc} and ${missed}:\n${log2}")
endif()
string(JSON first_from_store GET ${report} rows 0 cases 0 from_store)
string(JSON again_from_store GET ${report2} rows 0 cases 0 from_store)
if(first_from_store OR NOT again_from_store)
  message(FATAL_ERROR "the still tank's case: from the store on the first run ${first_from_store}, on the rerun "
                      "${again_from_store}; the rerun must answer it from the store:\n${log2}")
endif()
# The report of what the store holds, running nothing: the same verdicts,
# every case from the store; and a store that is not there is refused.
execute_process(COMMAND ${WECOPT} validate --tier quick --report-only --out ${OUT}-report-only --db ${OUT}/validation.db
                        --data ${OUT}/data
                RESULT_VARIABLE rc3 OUTPUT_QUIET ERROR_VARIABLE log3)
file(READ ${OUT}-report-only/report.json report3)
string(JSON missed3 GET ${report3} verdicts missed)
string(JSON met3 GET ${report3} verdicts met)
string(JSON only3 GET ${report3} report_only)
if(NOT rc3 EQUAL rc OR NOT missed3 EQUAL missed OR NOT met3 EQUAL met OR NOT only3)
  message(FATAL_ERROR "--report-only gave exit ${rc3}, ${met3} met and ${missed3} missed (report_only ${only3}); "
                      "the run gave ${rc}, ${met} and ${missed}:\n${log3}")
endif()
execute_process(COMMAND ${WECOPT} validate --tier quick --report-only --out ${OUT}-none --db ${OUT}-none/absent.db
                RESULT_VARIABLE rc4 OUTPUT_QUIET ERROR_VARIABLE log4)
if(rc4 EQUAL 0 OR NOT log4 MATCHES "there is no store")
  message(FATAL_ERROR "--report-only on a missing store exited ${rc4}:\n${log4}")
endif()
# Two seeds of the still tank in the same store: seed 0 is the case already
# run (answered from the store), seed 1 runs; every check carries both
# seeds' values and their spread.
execute_process(COMMAND ${WECOPT} validate --tier quick --only still_tank --seeds 2 --threads 2 --out ${OUT}-seeds
                        --db ${OUT}/validation.db --data ${OUT}/data
                RESULT_VARIABLE rc5 OUTPUT_QUIET ERROR_VARIABLE log5)
file(READ ${OUT}-seeds/report.json report5)
string(JSON seeds5 GET ${report5} seeds)
string(JSON count5 GET ${report5} rows 0 checks 0 seeds count)
string(JSON ncases5 LENGTH ${report5} rows 0 cases)
string(JSON seed0_from_store GET ${report5} rows 0 cases 0 from_store)
string(JSON seed1_name GET ${report5} rows 0 cases 1 name)
string(JSON seed1_from_store GET ${report5} rows 0 cases 1 from_store)
if(NOT seeds5 EQUAL 2 OR NOT count5 EQUAL 2 OR NOT ncases5 EQUAL 2 OR NOT seed0_from_store OR seed1_from_store
   OR NOT seed1_name STREQUAL "still_tank.quick.seed1")
  message(FATAL_ERROR "--seeds 2: seeds ${seeds5}, values per check ${count5}, cases ${ncases5} (seed 0 from the store "
                      "${seed0_from_store}; ${seed1_name} from the store ${seed1_from_store}):\n${log5}")
endif()
