lamas_add_test(NAME reproduce_unit_test SRCS stats_test.cpp lock_in_test.cpp plan_test.cpp
  DEPS lamas::reproduce)
# The paper's qualitative claims at quick scale: about a minute on 2 cores.
lamas_add_test(NAME reproduce_claims_test SRCS quick_claims_test.cpp DEPS lamas::reproduce
  LABELS reproduce)
