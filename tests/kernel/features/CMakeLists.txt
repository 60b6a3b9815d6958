# features: SUSAN.
lwv_unit_test(susan_test)
