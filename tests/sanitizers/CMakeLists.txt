# The asan test preset preloads this (see no_dlclose.c); tiny, so it is built always.
add_library(gltexlab_no_dlclose MODULE no_dlclose.c)
target_compile_options(gltexlab_no_dlclose PRIVATE ${GLTEXLAB_WARNINGS})
