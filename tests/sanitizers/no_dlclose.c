/* Preloaded in the asan test preset: dlclose does nothing, so a library stays mapped until the
 * process ends. eglTerminate unloads Mesa's driver (swrast_dri.so); LeakSanitizer then finds
 * memory its globals pointed to unreferenced, and cannot name the module of the frames, so no
 * suppression could match them. With the driver kept, what LSan reports is named. */
int dlclose(void *handle);
int dlclose(void *handle) {
    (void)handle;
    return 0;
}
