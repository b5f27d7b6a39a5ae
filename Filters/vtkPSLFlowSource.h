/**
 * @class   vtkPSLFlowSource
 * @brief   Samples an analytic 3D vector field (tornado, ABC, rotation, saddle, spiral sink)
 *          onto vtkImageData.
 *
 * vtkPSLFlowSource is a source (no inputs) producing vtkImageData with a 3-component point array
 * (named VectorArrayName, default "Velocity", set as the active vectors) and, when
 * GenerateMagnitude is on, a 1-component point array "Magnitude" (its Euclidean norm, set as the
 * active scalars). The component type is OutputScalarType (VTK_FLOAT by default, or
 * VTK_DOUBLE).
 *
 * Geometry: the image has WholeExtent, Origin and Spacing; by default 128^3 points covering the
 * canonical cube [-1, 1]^3 (Origin -1, Spacing 2/127). Changing WholeExtent does not change the
 * Spacing. A point at physical position c is mapped affinely from the canonical cube onto the
 * field's natural domain, q = lo + (c + 1) / 2 * (hi - lo), and the field is evaluated at q
 * (points outside [-1, 1]^3 map outside the natural domain, which is fine: the fields are
 * defined everywhere). The natural domains:
 *
 * - TORNADO: [0, 1]^3, Roger Crawfis' procedural tornado (the classic gen_tornado generator);
 *   its frame-time argument is Time.
 * - ABC: [0, 2 pi]^3, the Arnold-Beltrami-Childress flow with A = sqrt(3), B = sqrt(2), C = 1.
 * - RIGID_ROTATION: [-1, 1]^3, v = (-y, x, 0), rotation about the z axis.
 * - SADDLE: [-1, 1]^3, v = (x, -y, 0).
 * - SPIRAL_SINK: [-1, 1]^3, v = (-a x - y, x - a y, -a z), a = 0.2.
 *
 * The stored vectors are the field's values v(q), not rescaled by the map: because the map is an
 * isotropic scaling (by 1/2 for the tornado, by pi for ABC, 1 for the others), the streamlines of
 * the image are exactly the images of the field's streamlines; only the speed along them differs
 * by that constant factor.
 *
 * The source honours the requested update extent: RequestInformation announces WHOLE_EXTENT,
 * ORIGIN, SPACING and CAN_PRODUCE_SUB_EXTENT, and RequestData allocates and evaluates only the
 * update extent (clipped to the whole extent), so that in parallel every rank computes just its
 * own brick. Evaluation uses vtkSMPTools.
 */

#ifndef vtkPSLFlowSource_h
#define vtkPSLFlowSource_h

#include "PSLFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class PSLFILTERS_EXPORT vtkPSLFlowSource : public vtkImageAlgorithm
{
public:
  static vtkPSLFlowSource* New();
  vtkTypeMacro(vtkPSLFlowSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The analytic fields (values of FieldType).
  enum FieldTypes
  {
    TORNADO = 0,
    ABC = 1,
    RIGID_ROTATION = 2,
    SADDLE = 3,
    SPIRAL_SINK = 4
  };

  ///@{
  /**
   * Which field to sample, one of FieldTypes. Default TORNADO.
   */
  vtkSetClampMacro(FieldType, int, TORNADO, SPIRAL_SINK);
  vtkGetMacro(FieldType, int);
  void SetFieldTypeToTornado() { this->SetFieldType(TORNADO); }
  void SetFieldTypeToABC() { this->SetFieldType(ABC); }
  void SetFieldTypeToRigidRotation() { this->SetFieldType(RIGID_ROTATION); }
  void SetFieldTypeToSaddle() { this->SetFieldType(SADDLE); }
  void SetFieldTypeToSpiralSink() { this->SetFieldType(SPIRAL_SINK); }
  ///@}

  ///@{
  /**
   * The whole extent of the image, {imin, imax, jmin, jmax, kmin, kmax}.
   * Default {0, 127, 0, 127, 0, 127} (128^3 points).
   */
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  ///@{
  /**
   * Physical position of the point with structured index (0, 0, 0). Default (-1, -1, -1).
   */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /**
   * Distance between neighbouring points along each axis. Default 2/127 on every axis, so that
   * the default whole extent covers the canonical cube [-1, 1]^3 exactly.
   */
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  ///@}

  ///@{
  /**
   * The tornado's time (frame) argument; the other fields are steady and ignore it. Default 0.
   */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /**
   * Whether to add the point array "Magnitude" (the vectors' norms). Default off.
   */
  vtkSetMacro(GenerateMagnitude, vtkTypeBool);
  vtkGetMacro(GenerateMagnitude, vtkTypeBool);
  vtkBooleanMacro(GenerateMagnitude, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Name of the vector point array. Default "Velocity".
   */
  vtkSetStringMacro(VectorArrayName);
  vtkGetStringMacro(VectorArrayName);
  ///@}

  ///@{
  /**
   * Component type of the output arrays: VTK_FLOAT (default) or VTK_DOUBLE.
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToFloat();
  void SetOutputScalarTypeToDouble();
  ///@}

protected:
  vtkPSLFlowSource();
  ~vtkPSLFlowSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int FieldType;
  int WholeExtent[6];
  double Origin[3];
  double Spacing[3];
  double Time;
  vtkTypeBool GenerateMagnitude;
  char* VectorArrayName;
  int OutputScalarType;

private:
  vtkPSLFlowSource(const vtkPSLFlowSource&) = delete;
  void operator=(const vtkPSLFlowSource&) = delete;
};

#endif
