// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLPluginStartup
 * @brief   What the plugin does when ParaView loads it (the plugin's initializer).
 *
 * In a pvbatch or Catalyst run on several ranks, ParaView runs its X display test on each rank
 * when the first view is created, and a rank whose test fails (for example a lost connection
 * race when several ranks share one X server) turns remote rendering off for itself alone: the
 * ranks then take different paths in the first data delivery and ParaView deadlocks, whatever
 * the representation (docs/reliability.md; scripts/repro-paraview-hang reproduces it without
 * this plugin). SkipXDisplayTestInParallelBatch() gives ParaView its own
 * `--disable-xdisplay-test` option in that case, so that every rank renders and a rank without
 * a display stops with ParaView's "bad X server connection" error instead. It changes nothing
 * in a single-process run, in pvserver (whose client falls back to local rendering when the
 * test fails), or once a view exists (the test's result is kept by then).
 */
#ifndef vtkPSLPluginStartup_h
#define vtkPSLPluginStartup_h

#include "PSLRepresentationModule.h" // for export macro

class PSLREPRESENTATION_EXPORT vtkPSLPluginStartup
{
public:
  /// The plugin's initializer (paraview_add_plugin's INITIALIZERS); see the class comment.
  static void SkipXDisplayTestInParallelBatch();

  vtkPSLPluginStartup() = delete;
};

#endif
