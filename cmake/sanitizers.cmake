# DANCECUT_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target of the build.
# Tests run with LSAN_OPTIONS pointing at cmake/sanitizer/lsan.supp (third-party caches only).
if(DANCECUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
