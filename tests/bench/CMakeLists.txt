# Benchmarks print figures; they are not timed tests. `ninja benchmark` runs
# scripts/run-benchmark.sh: whole-process hes-conv against osgconv, hes-pipeline on the real
# cases, then sg_bench.
find_package(benchmark REQUIRED)

add_executable(sg_bench SmoothingBench.cpp)
target_link_libraries(sg_bench PRIVATE sg benchmark::benchmark)
target_compile_definitions(sg_bench PRIVATE
  HES_BENCH_MESH="${HES_SHARED_DATA}/liver-surface-msml/LiverSurface.stl")

add_custom_target(benchmark
  COMMAND ${CMAKE_COMMAND} -E env "HES_SHARED_DATA=${HES_SHARED_DATA}"
          bash ${CMAKE_SOURCE_DIR}/scripts/run-benchmark.sh ${CMAKE_BINARY_DIR}
  DEPENDS hes-conv hes-pipeline sg_bench
  USES_TERMINAL
  COMMENT "hes-conv against osgconv, and the smoothing micro benchmark")
foreach(plugin stl osgt dicom_stage levelset_stage surface_stage volume_stage)
  if(TARGET hesplugin_${plugin})
    add_dependencies(benchmark hesplugin_${plugin})
  endif()
endforeach()
