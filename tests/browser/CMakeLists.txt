# Headless Chromium loads the replay page and the isometric SVGs (check_in_chromium.sh); the
# test is skipped (exit 77) where Chromium is not installed. Screenshots stay in screenshots/.
add_test(NAME browser_replay_and_pictures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_in_chromium.sh $<TARGET_FILE:termes>
                 ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(browser_replay_and_pictures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
