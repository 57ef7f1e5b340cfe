# cmake -DSRPS_BUILD=... -DWORK=... -DGENERATOR=... -DCXX=... -DCUBE=... -P run_consumer.cmake
# Installs the srps build into WORK/prefix, builds the consumer project against that install
# alone, and runs it on CUBE. Any failing step fails the test with that step's output.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}):\n${output}")
  endif()
  message(STATUS "${what}: ok")
  if(what STREQUAL "run")
    message(STATUS "${output}")
  endif()
endfunction()

if(NOT EXISTS ${CUBE})
  message(STATUS "consumer skipped: ${CUBE} is missing (Debian libcgal-demo has it)")
  return()
endif()
file(REMOVE_RECURSE ${WORK})
run_step(install ${CMAKE_COMMAND} --install ${SRPS_BUILD} --prefix ${WORK}/prefix)
run_step(configure ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR} -B ${WORK}/build -G ${GENERATOR}
         -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix
         -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run_step(build ${CMAKE_COMMAND} --build ${WORK}/build)
run_step(run ${WORK}/build/srps_consumer ${CUBE})
