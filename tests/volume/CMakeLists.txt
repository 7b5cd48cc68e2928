facetray_add_test(scene_camera_test SOURCES camera_test.cpp LIBS facetray_scene_core)
facetray_add_test(scene_transfer_function_test SOURCES transfer_function_test.cpp LIBS facetray_scene_core)
facetray_add_test(volume_sources_test SOURCES procedural_fields_test.cpp nrrd_reader_test.cpp
                  LIBS facetray_volume_core ZLIB::ZLIB)
facetray_add_test(volume_reference_marcher_test SOURCES reference_marcher_test.cpp optical_model_test.cpp LIBS facetray_volume_core)
facetray_add_test(volume_loop_limit_test SOURCES driver_loop_limit_test.cpp LIBS facetray_volume_core)
