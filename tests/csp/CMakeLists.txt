# Tests of the generic CSP engine (csp/) and of the example models of csp-examples.
termes_add_test_executable(csp_tests
  SOURCES
    test_support.cpp
    random_problems.cpp
    constraints_test.cpp
    deep_search_test.cpp
    examples_test.cpp
    limits_test.cpp
    nqueens_test.cpp
    orderings_test.cpp
    random_csp_test.cpp
    tutorial_test.cpp
  LIBRARIES
    termes_csp csp_example_models)

# csp-examples from the command line: the contract line (docs/guide.md) and exit
# status 2 on bad input.
foreach(case "nqueens;8;--all;solutions=92 nodes=767 failures=292 seconds=[0-9]+[.][0-9]+"
             "colouring;australia;--all;solutions=18 nodes="
             "colouring;petersen;--all;solutions=120 nodes="
             "sudoku;--all;solutions=1 nodes="
             "sudoku;--bundled;escargot;--propagation;mac;solutions=1 nodes=")
  list(POP_BACK case expected)
  string(JOIN "_" test_name ${case})
  add_test(NAME "csp-examples:${test_name}" COMMAND csp-examples ${case})
  set_tests_properties("csp-examples:${test_name}" PROPERTIES
                       PASS_REGULAR_EXPRESSION "(^|\n)${expected}[^\n]*\n?$")
endforeach()
foreach(case "nqueens;0" "nqueens;x" "nqueens;8;--ordering;best" "nqueens"
             "sudoku;/nonexistent/puzzle.txt" "sudoku;--bundled;none"
             "colouring;petersen;--colours;0" "colouring;/nonexistent/graph.col")
  string(JOIN "_" test_name ${case})
  add_test(NAME "csp-examples:bad_input_${test_name}"
           COMMAND sh -c "\"$0\" \"$@\"; test $? -eq 2" $<TARGET_FILE:csp-examples> ${case})
endforeach()
# Exit statuses: 1 no solution exists (3 queens), 11 a limit stopped the search first, 0 with
# the long ordering names shared with termes compile.
foreach(case "1;nqueens;3" "11;nqueens;16;--all;--node-limit;100"
             "0;nqueens;8;--ordering;smallest-domain;--values;least-constraining;--quiet")
  list(POP_FRONT case expected_status)
  string(JOIN "_" test_name ${case})
  add_test(NAME "csp-examples:status_${expected_status}_${test_name}"
           COMMAND sh -c "\"$0\" \"$@\" >/dev/null; test $? -eq ${expected_status}"
                   $<TARGET_FILE:csp-examples> ${case})
endforeach()
