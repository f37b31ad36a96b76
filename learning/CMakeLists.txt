# The libtorch training tool (docs/learning.md). This folder is the only place that links torch: the planning
# library and its tests run the exported model with Eigen.

# The tool's command line needs no torch: it is built without the tool too, for its fuzz target (tests/fuzz/).
ompl_dirt_add_tool_library(ompl_dirt_train_command_line SOURCES TrainCommandLine.cpp LIBRARIES ompl_dirt_cli)
target_include_directories(ompl_dirt_train_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
if(NOT OMPL_DIRT_BUILD_TRAINING)
    return()
endif()

find_package(Torch REQUIRED)

# The torch network, its export to the model file, and training (src/); the tool is flags and printing.
ompl_dirt_add_tool_library(ompl_dirt_training SOURCES src/ManeuverNet.cpp src/Training.cpp
                           LIBRARIES ompl_dirt ${TORCH_LIBRARIES} PRIVATE_LIBRARIES ${CMAKE_DL_LIBS}
                           INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/src NOT_PEDANTIC)
ompl_dirt_add_tool(ompl_dirt_train ompl_dirt_train.cpp LIBRARIES ompl_dirt_train_command_line ompl_dirt_training
                   INSTALL NOT_PEDANTIC)

if(OMPL_DIRT_BUILD_TESTS)
    # The Eigen forward against the libtorch forward (random and trained networks, FC and Conv), training
    # determinism, and the model-file round trip through torch.
    find_package(GTest REQUIRED)
    include(GoogleTest)
    add_executable(ompl_dirt_training_tests tests/TrainingTest.cpp)
    target_link_libraries(ompl_dirt_training_tests PRIVATE ompl_dirt_training GTest::gtest GTest::gtest_main)
    target_compile_options(ompl_dirt_training_tests PRIVATE -Wall -Wextra)
    gtest_discover_tests(ompl_dirt_training_tests TEST_PREFIX learning. DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS learning TIMEOUT 300 ENVIRONMENT OPENBLAS_NUM_THREADS=1)

    # Bad command lines: exit code 2 and one stderr line "ompl_dirt_train: error: ..." (tests/cli/UsageErrorTest.cmake).
    function(ompl_dirt_train_usage_test name expect)
        ompl_dirt_usage_test(learning_train_${name} ompl_dirt_train "${expect}" LABEL learning ARGS ${ARGN})
    endfunction()
    ompl_dirt_train_usage_test(no_data "--data" --arch fc --out m.model)
    ompl_dirt_train_usage_test(bad_arch "--arch" --data d.data --arch rnn --out m.model)
    ompl_dirt_train_usage_test(no_out "--out" --data d.data --arch fc)
    ompl_dirt_train_usage_test(bad_epochs "--epochs" --data d.data --arch fc --out m.model --epochs 0)
    ompl_dirt_train_usage_test(bad_lr "--lr" --data d.data --arch fc --out m.model --lr abc)
    ompl_dirt_train_usage_test(bad_validation "--validation" --data d.data --arch conv --out m.model --validation 1)
    ompl_dirt_train_usage_test(unknown_flag "--frobnicate" --data d.data --arch fc --out m.model --frobnicate)
    ompl_dirt_train_usage_test(missing_value "--seed" --data d.data --arch fc --out m.model --seed)
    ompl_dirt_train_usage_test(missing_data_file "no-such-file.ods" --data no-such-file.ods --arch fc --out m.model)
    ompl_dirt_train_usage_test(unwritable_out "--out" --data d.data --arch fc --out /no/such/dir/m.model)
    # A name longer than the system's NAME_MAX (found by fuzz_train_flags: it ended the tool with exit code 1).
    string(REPEAT "x" 300 too_long_name)
    ompl_dirt_train_usage_test(out_name_too_long "--out" --data d.data --arch fc --out ${too_long_name}.model)

    # End to end: a small data set from the collector, a short training run per architecture, a loadable model.
    if(TARGET ompl_dirt_collect)
        set(data_dir ${CMAKE_CURRENT_BINARY_DIR}/end_to_end)
        add_test(NAME learning_collect_small
                 COMMAND ompl_dirt_collect --out ${data_dir} --worlds 0:2 --iterations 600
                         --quiet)
        set_tests_properties(learning_collect_small PROPERTIES LABELS learning TIMEOUT 120
                                                               FIXTURES_SETUP learning_small_data)
        foreach(arch fc conv)
            add_test(NAME learning_train_${arch}_end_to_end
                     COMMAND ompl_dirt_train --data ${data_dir}/shard_1_0.ods ${data_dir}/shard_1_1.ods --arch ${arch}
                             --out ${data_dir}/${arch}.model --epochs 2 --seed 3)
            set_tests_properties(learning_train_${arch}_end_to_end PROPERTIES
                                 LABELS learning TIMEOUT 120 FIXTURES_REQUIRED learning_small_data
                                 PASS_REGULAR_EXPRESSION "wrote .*${arch}.model")
        endforeach()
    endif()
endif()
