# The motion database (SQLite): schema, migrations, loading, writing, maintenance;
# it holds the motions and the learned joint estimator (lib/forest) they were enrolled with.
# schema.sql is embedded as a C++ raw string (generated header), so the schema has
# exactly one source file.
set(DEPTHCAP_SCHEMA_SQL ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEPTHCAP_SCHEMA_SQL})
file(READ ${DEPTHCAP_SCHEMA_SQL} DEPTHCAP_SCHEMA_TEXT)
configure_file(schema_sql.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/store/schema_sql.h @ONLY)

depthcap_library(depthcap_store
  SOURCES sha256.cc sqlite.cc schema.cc codec.cc motion.cc load.cc verify.cc write_lock.cc write.cc maintain.cc
          text_format.cc
  DEPS depthcap_core depthcap_descriptor depthcap_forest dep::sqlite)
target_include_directories(depthcap_store PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
