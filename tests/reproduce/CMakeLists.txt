lamas_add_test(NAME reproduce_unit_test SRCS stats_test.cpp lock_in_test.cpp plan_test.cpp
  DEPS lamas::reproduce)
# The whole `lamas reproduce --experiment all --scale quick`, in-process, and the
# paper's qualitative claims on it: about 90 CPU seconds, under 2 minutes on 2 cores.
lamas_add_test(NAME reproduce_claims_test SRCS quick_claims_test.cpp DEPS lamas::reproduce lamas::test_support
  LABELS reproduce)
