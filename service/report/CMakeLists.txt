# The pages for a browser: the index and the reports of jobs and fits, plain HTML with the
# pictures inline, and the headers they are served with.
indicial_service_layer(report)
target_link_libraries(indicial_report PUBLIC indicial_api indicial_http indicial_store
                      indicial_core)
