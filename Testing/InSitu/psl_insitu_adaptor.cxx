// The Catalyst adaptor of the in situ mini-simulation: see psl_insitu_adaptor.h.
#include "psl_insitu_adaptor.h"

#include <vtkCLIOptions.h>
#include <vtkCPDataDescription.h>
#include <vtkCPInputDataDescription.h>
#include <vtkCPProcessor.h>
#include <vtkCPPythonScriptV2Pipeline.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkMPI.h> // vtkMPICommunicatorOpaqueComm
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkProcessModule.h>
#include <vtkRemotingCoreConfiguration.h>
#include <vtkSmartPointer.h>

#include <cstdio>

namespace {
// the channel's name: the script's TrivialProducer has this registration name
const char* const Channel = "input";

// a point array backed by the solver's memory (not copied, not freed by VTK)
vtkSmartPointer<vtkDoubleArray> WrapArray(
  const char* name, double* data, int components, vtkIdType n)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetArray(data, n * components, /*save*/ 1);
  return array;
}

// ParaView's --disable-xdisplay-test, given after Catalyst started ParaView (vtkCPProcessor
// parses no command line of ours) and before the script's first view asks for the capabilities
bool SkipXDisplayTest()
{
  vtkNew<vtkCLIOptions> cli;
  cli->SetAllowExtras(true);
  if (!vtkRemotingCoreConfiguration::GetInstance()->PopulateOptions(
        cli, vtkProcessModule::PROCESS_BATCH))
  {
    return false;
  }
  char name[] = "psl_insitu_sim";
  char flag[] = "--disable-xdisplay-test";
  char* args[] = { name, flag, nullptr };
  int argc = 2;
  char** argv = args;
  return cli->Parse(argc, argv) &&
         vtkRemotingCoreConfiguration::GetInstance()->GetDisableXDisplayTests();
}

vtkSmartPointer<vtkImageData> MakeGrid(const PslInSituPiece& piece)
{
  auto grid = vtkSmartPointer<vtkImageData>::New();
  grid->SetOrigin(piece.Origin[0], piece.Origin[1], piece.Origin[2]);
  grid->SetSpacing(piece.Spacing[0], piece.Spacing[1], piece.Spacing[2]);
  const int* e = piece.Extent;
  const bool empty = e[1] < e[0] || e[3] < e[2] || e[5] < e[4];
  if (empty)
  {
    grid->SetExtent(0, -1, 0, -1, 0, -1);
    return grid;
  }
  grid->SetExtent(e[0], e[1], e[2], e[3], e[4], e[5]);
  const vtkIdType n = grid->GetNumberOfPoints();
  if (piece.Temperature)
  {
    grid->GetPointData()->AddArray(WrapArray("temperature", piece.Temperature, 1, n));
    grid->GetPointData()->SetActiveScalars("temperature");
  }
  if (piece.Velocity)
  {
    grid->GetPointData()->AddArray(WrapArray("velocity", piece.Velocity, 3, n));
    grid->GetPointData()->SetActiveVectors("velocity");
  }
  return grid;
}
} // namespace

struct PslInSituAdaptor::Internals
{
  vtkNew<vtkCPProcessor> Processor;
  vtkNew<vtkCPDataDescription> Description;
};

PslInSituAdaptor::~PslInSituAdaptor()
{
  this->Finalize();
}

bool PslInSituAdaptor::Initialize(MPI_Comm comm, const std::string& script, bool skipXDisplayTest)
{
  this->Finalize();
  this->State = new Internals;
  // (Catalyst on MPI_COMM_WORLD: with a communicator of its own, vtkCPProcessor frees its
  // duplicate after MPI_Finalize, at exit, which aborts Open MPI)
  if (comm == MPI_COMM_WORLD)
  {
    this->State->Processor->Initialize();
  }
  else
  {
    vtkMPICommunicatorOpaqueComm opaque(&comm);
    this->State->Processor->Initialize(opaque);
  }
  if (skipXDisplayTest && !SkipXDisplayTest())
  {
    std::fprintf(stderr, "psl_insitu: could not switch ParaView's X display test off\n");
  }
  vtkNew<vtkCPPythonScriptV2Pipeline> pipeline;
  if (!pipeline->Initialize(script.c_str()))
  {
    std::fprintf(stderr, "psl_insitu: cannot load the Catalyst script '%s': no in situ output\n",
      script.c_str());
    this->Finalize();
    return false;
  }
  this->State->Processor->AddPipeline(pipeline);
  this->State->Description->AddInput(Channel);
  return true;
}

bool PslInSituAdaptor::CoProcess(const PslInSituPiece& piece, double time, int step)
{
  if (!this->State)
  {
    return true; // no Catalyst: nothing to do
  }
  vtkCPDataDescription* description = this->State->Description;
  description->SetTimeData(time, step);
  if (!this->State->Processor->RequestDataDescription(description))
  {
    return true; // the script wants nothing at this step
  }
  vtkCPInputDataDescription* input = description->GetInputDescriptionByName(Channel);
  vtkSmartPointer<vtkImageData> grid = MakeGrid(piece);
  input->SetGrid(grid);
  input->SetWholeExtent(piece.WholeExtent[0], piece.WholeExtent[1], piece.WholeExtent[2],
    piece.WholeExtent[3], piece.WholeExtent[4], piece.WholeExtent[5]);
  const bool ok = this->State->Processor->CoProcess(description) != 0;
  input->SetGrid(nullptr); // the arrays' memory belongs to the solver
  return ok;
}

void PslInSituAdaptor::Finalize()
{
  if (this->State)
  {
    this->State->Processor->Finalize();
    delete this->State;
    this->State = nullptr;
  }
}
