lamas_add_test(NAME reproduce_unit_test SRCS stats_test.cpp lock_in_test.cpp plan_test.cpp scaling_test.cpp
  DEPS lamas::reproduce)
# The whole `lamas reproduce --experiment all --scale quick`, in-process, and the
# paper's qualitative claims on it: about 90 CPU seconds, under 2 minutes on 2 cores.
lamas_add_test(NAME reproduce_claims_test SRCS quick_claims_test.cpp DEPS lamas::reproduce lamas::test_support
  LABELS reproduce)
# `lamas reproduce --experiment scaling --scale quick`, in-process, and the claims
# the quick study measures robustly: about 40 CPU seconds, under 60 s on 2 cores.
lamas_add_test(NAME scaling_claims_test SRCS scaling_claims_test.cpp DEPS lamas::reproduce lamas::test_support
  LABELS reproduce)
