# The deformation demos of examples/deform: each runs `scadform deform` and checks that the
# surface follows the pose near every handle (tests/demos/check_deform.awk). The homework
# demos run on frame only (the others take minutes); they skip when ../shared is absent.
set(demos ${CMAKE_SOURCE_DIR}/examples/deform)
set(run bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh $<TARGET_FILE:scadform>)

add_test(NAME demos/lattice
  COMMAND ${run} ${CMAKE_SOURCE_DIR}/examples/parametric_lattice.scad ${demos}/lattice_handles.txt
          ${demos}/lattice_pose.txt 5 0.1)
add_test(NAME demos/trivet
  COMMAND ${run} ${CMAKE_SOURCE_DIR}/examples/htree_trivet.scad ${demos}/trivet_handles.txt
          ${demos}/trivet_pose.txt 5 0.1 -- -p ${CMAKE_SOURCE_DIR}/examples/htree_trivet.json
          -P small_coaster)
add_test(NAME demos/frame
  COMMAND ${run} ${SCADFORM_SHARED_DIR}/data/hw3/BBW/frame.stl
          ${SCADFORM_SHARED_DIR}/data/hw3/BBW/frame_handles.txt ${demos}/frame_pose.txt 5 0.2)
# (frame is coarse: 46 vertices, so a handle's neighbours are far apart and follow it less closely.)
# homework.sh end to end on frame: tetra, every weight method, a deform per method.
add_test(NAME demos/homework_frame
  COMMAND bash ${demos}/homework.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/homework_out frame)
set_tests_properties(demos/lattice demos/trivet demos/frame demos/homework_frame PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 300)
set_tests_properties(demos/homework_frame PROPERTIES
  ENVIRONMENT "SCADFORM=$<TARGET_FILE:scadform>;SHARED_DIR=${SCADFORM_SHARED_DIR}")

