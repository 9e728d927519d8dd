# gt_report: out/report.md and the gallery out/index.html from each demo's report.csv, and the
# README's demo table from the demos' --describe output. Plain C++17, no dependency.
add_executable(gt_report gt_report.cpp)
target_compile_options(gt_report PRIVATE ${GLTEXLAB_WARNINGS})
