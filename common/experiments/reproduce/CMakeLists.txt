# lamas_reproduce: `lamas reproduce`, the seed paper's section-7 evaluation.
lamas_add_library(NAME reproduce
  SRCS stats.cpp lock_in.cpp curve_runner.cpp plan.cpp executor.cpp claims.cpp presentation.cpp
       outputs.cpp report.cpp report_sections.cpp scaling.cpp scaling_outputs.cpp reproduce.cpp
  DEPS lamas::experiments lamas::baselines)
# The plot script's default location (overridable with $LAMAS_PLOT_SCRIPT).
target_compile_definitions(lamas_reproduce PRIVATE LAMAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
