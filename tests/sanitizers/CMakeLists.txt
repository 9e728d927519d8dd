# The asan test preset preloads this (see no_dlclose.c); tiny, so it is built always. It is
# never instrumented: the preload reaches every process a test starts, Xvfb and xauth included,
# and an AddressSanitizer library preloaded into a program built without it crashes that
# program at start (SEGV at address 0 in the window tests).
add_library(gltexlab_no_dlclose MODULE no_dlclose.c)
target_compile_options(gltexlab_no_dlclose PRIVATE ${GLTEXLAB_WARNINGS} -fno-sanitize=all)
target_link_options(gltexlab_no_dlclose PRIVATE -fno-sanitize=all)
