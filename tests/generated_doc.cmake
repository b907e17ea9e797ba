# A generated doc must equal its generator's output:
#   cmake -DCOMMAND="prog;args" -DDOC=docs/x.md -P generated_doc.cmake
execute_process(COMMAND ${COMMAND} OUTPUT_VARIABLE generated RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${COMMAND} failed (${status})")
endif()
file(READ ${DOC} committed)
if(NOT generated STREQUAL committed)
  string(REPLACE ";" " " shown "${COMMAND}")
  message(FATAL_ERROR "${DOC} is stale: regenerate it with `${shown} > ${DOC}`")
endif()
