# Checks of the files the repository ships, beside the code they describe.

# docs/nodes.md is `c2f nodes --markdown`: fails, naming the regenerate command, when they differ.
add_test(NAME docs_nodes_md
         COMMAND ${CMAKE_COMMAND} -DC2F=$<TARGET_FILE:c2f> -DPAGE=${PROJECT_SOURCE_DIR}/docs/nodes.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_nodes_md.cmake)

# Every shipped XML file is well-formed for xmllint (skipped, with a message, when it is missing).
add_test(NAME shipped_xml_well_formed COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-xml.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(shipped_xml_well_formed PROPERTIES SKIP_RETURN_CODE 77)

# `make demo` builds only what it runs (the c2f executable): its dry run names one target.
add_test(NAME make_demo_builds_only_c2f
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_target.sh ${PROJECT_SOURCE_DIR})
