# The application: every route of the API on the HTTP adapter, the store and the job runner.
indicial_service_layer(app)
target_link_libraries(indicial_app PUBLIC indicial_report indicial_jobs indicial_http indicial_api indicial_store
                      indicial_core)
