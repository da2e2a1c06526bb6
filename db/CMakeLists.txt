# c2f_db: the trial database (docs/design.md §9). schema.sql is embedded at configure time, so the
# binaries do not read the source tree.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql C2F_SCHEMA_SQL)
configure_file(schema_sql.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/db/schema_sql.hpp @ONLY)

add_library(c2f_db
  database.cpp
  statement.cpp
  migrations.cpp
  trial_logger.cpp
  queries.cpp
  tables.cpp
  export.cpp
  json.cpp
  merge.cpp
  btlog_export.cpp
  bt_observer.cpp)
c2f_public_headers(c2f_db db)
target_include_directories(c2f_db PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# c2f_bt: bt_observer.cpp, the adapter from the engine's observer to the logger (db → bt).
# c2f_stats: the paper tables' statistics (tables.hpp).
target_link_libraries(c2f_db PUBLIC c2f_bt c2f_stats SQLite::SQLite3 nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt c2f_warnings)
target_compile_definitions(c2f_db PRIVATE C2F_DB_VERSION="${PROJECT_VERSION}")
