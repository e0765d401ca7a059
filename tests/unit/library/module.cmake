# The library_db tests make SQLite files that are no library and read the file's own tables with
# the sqlite3 API, as a user's script would (a library dependency; public domain).
target_link_libraries(${target} PRIVATE PkgConfig::sqlite3)
