# Viewer tests: the scripted viewer under Xvfb (Mesa's software OpenGL), checked by the files it
# saves. png_stats reads screenshots with stb_image.
add_executable(png_stats png_stats.cpp)
target_include_directories(png_stats PRIVATE /usr/include/stb)
target_link_libraries(png_stats PRIVATE stb)

foreach(t click_drag screenshot homework_files)
  add_test(NAME viewer/${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh)
  set_tests_properties(viewer/${t} PROPERTIES
    ENVIRONMENT "SCADFORM=$<TARGET_FILE:scadform>;PNG_STATS=$<TARGET_FILE:png_stats>;SHARED_DIR=${SCADFORM_SHARED_DIR}"
    SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK xvfb)
endforeach()
