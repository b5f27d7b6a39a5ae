/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * LD_PRELOAD shim for sanitizer runs (scripts/sanitize): dlclose() does nothing.
 *
 * Mesa unloads its DRI driver (swrast_dri.so, with libLLVM) when a display connection closes, and
 * Open MPI unloads its MCA components (mca_*.so) in MPI_Finalize. LeakSanitizer only symbolizes
 * the allocation stacks at exit, when those modules are gone: their frames print as
 * "(<unknown module>)" or as bogus offsets into whatever is mapped there later, and the `leak:`
 * entries of lsan.supp cannot match them. Keeping every module loaded makes each frame
 * attributable. Built without sanitizers (it is also preloaded into mpirun, which is not
 * instrumented); the instrumented executables then need ASAN_OPTIONS=verify_asan_link_order=0,
 * since the shim comes before libasan in the link order.
 */
int dlclose(void* handle)
{
  (void)handle;
  return 0;
}
