# Benchmark apps (not tests: nothing here asserts a speed).
#   rotordrop_benchmark       every paper case in every engine/integrator, medians and ratios
#   rotordrop_rhs_benchmark   Google Benchmark of one right-hand-side evaluation
#   rotordrop_sensitivity     the perturbation study of docs/sensitivity.md
#   rotordrop_output_interval_benchmark  cost against the output interval (docs/performance.md)
#   rotordrop_flexible_benchmark  cost of a flexible rotor against its node count (docs/performance.md)
#   rotordrop_node_body_benchmark one Simbody evaluation, rotor nodes as one body against the chain
add_executable(rotordrop_benchmark PaperCasesBenchmark.cpp)
target_link_libraries(rotordrop_benchmark PRIVATE rotordrop rotordrop_direct)
target_compile_definitions(rotordrop_benchmark PRIVATE ROTORDROP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(rotordrop_benchmark PRIVATE -Wall -Wextra)

add_executable(rotordrop_rhs_benchmark RhsBenchmark.cpp)
target_link_libraries(rotordrop_rhs_benchmark PRIVATE rotordrop_direct rotordrop_model benchmark::benchmark)
target_compile_definitions(rotordrop_rhs_benchmark PRIVATE ROTORDROP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(rotordrop_rhs_benchmark PRIVATE -Wall -Wextra)

# The perturbation study of docs/sensitivity.md (direct formulation only).
add_executable(rotordrop_sensitivity SensitivityStudy.cpp)
target_link_libraries(rotordrop_sensitivity PRIVATE rotordrop_direct rotordrop_model)
target_compile_definitions(rotordrop_sensitivity PRIVATE ROTORDROP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(rotordrop_sensitivity PRIVATE -Wall -Wextra)

# Wall time, evaluations and steps against the output interval (docs/performance.md).
add_executable(rotordrop_output_interval_benchmark OutputIntervalBenchmark.cpp)
target_link_libraries(rotordrop_output_interval_benchmark PRIVATE rotordrop rotordrop_direct)
target_compile_definitions(rotordrop_output_interval_benchmark PRIVATE ROTORDROP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(rotordrop_output_interval_benchmark PRIVATE -Wall -Wextra)

# Cost of a flexible rotor against its node count, both engines (docs/performance.md).
add_executable(rotordrop_flexible_benchmark FlexibleRotorBenchmark.cpp)
target_link_libraries(rotordrop_flexible_benchmark PRIVATE rotordrop rotordrop_direct)
target_compile_definitions(rotordrop_flexible_benchmark PRIVATE ROTORDROP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(rotordrop_flexible_benchmark PRIVATE -Wall -Wextra)

# One Simbody evaluation of a flexible rotor: node bodies as one body or the chain (docs/performance.md).
add_executable(rotordrop_node_body_benchmark NodeBodyBenchmark.cpp)
target_link_libraries(rotordrop_node_body_benchmark PRIVATE rotordrop)
target_compile_options(rotordrop_node_body_benchmark PRIVATE -Wall -Wextra)

# Study throughput, runs/s with 1 and 2 threads, both engines (docs/performance.md).
add_executable(rotordrop_study_benchmark StudyThroughputBenchmark.cpp)
target_link_libraries(rotordrop_study_benchmark PRIVATE rotordrop_study)
target_compile_definitions(rotordrop_study_benchmark PRIVATE ROTORDROP_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(rotordrop_study_benchmark PRIVATE -Wall -Wextra)
