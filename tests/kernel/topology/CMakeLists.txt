# topology: the contour tree pipeline and plateau order.
lwv_unit_test(topology_test)
lwv_unit_test(plateau_test)
