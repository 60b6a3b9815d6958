# bundle: the file format (compact, structured, assembled from bricks).
lwv_unit_test(bundle_test)
lwv_unit_test(compact_bundle_test)
lwv_unit_test(assembled_bundle_test)
lwv_unit_test(bundle_structure_test)
