# The regression manifests of data/regression/, run by `srps regress`: every data set through the
# pipeline against the metrics it must meet (those whose data is not on the machine are skipped).
add_test(NAME regression.pipeline_manifest
         COMMAND srps regress ${PROJECT_SOURCE_DIR}/data/regression/pipeline.yaml --out ${PROJECT_BINARY_DIR}/regression)
