// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLPluginStartup.h"

#include "vtkCLIOptions.h"
#include "vtkLogger.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkProcessModule.h"
#include "vtkRemotingCoreConfiguration.h"

//------------------------------------------------------------------------------
void vtkPSLPluginStartup::SkipXDisplayTestInParallelBatch()
{
  auto* pm = vtkProcessModule::GetProcessModule();
  auto* controller = vtkMultiProcessController::GetGlobalController();
  auto* config = vtkRemotingCoreConfiguration::GetInstance();
  if (!pm || vtkProcessModule::GetProcessType() != vtkProcessModule::PROCESS_BATCH || !controller ||
      controller->GetNumberOfProcesses() < 2 || !config || config->GetDisableXDisplayTests())
  {
    return;
  }
  // ParaView's configuration is set through its command-line options only: parse the one
  // option, as pvbatch would have
  vtkNew<vtkCLIOptions> cli;
  cli->SetAllowExtras(true);
  char name[] = "pvbatch";
  char flag[] = "--disable-xdisplay-test";
  char* args[] = { name, flag, nullptr };
  int argc = 2;
  char** argv = args;
  if (!config->PopulateOptions(cli, vtkProcessModule::PROCESS_BATCH) || !cli->Parse(argc, argv) ||
      !config->GetDisableXDisplayTests())
  {
    vtkLogF(WARNING, "Parallel Surface LIC: could not set --disable-xdisplay-test; ranks that "
                     "share one X server can deadlock in ParaView's first render");
    return;
  }
  if (controller->GetLocalProcessId() == 0)
  {
    vtkLogF(INFO, "Parallel Surface LIC: ParaView's --disable-xdisplay-test set on every rank "
                  "(its per-rank X display test can make the ranks' first render deadlock)");
  }
}
