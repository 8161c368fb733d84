<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="AbaqusWriter" class="vtkAbaqusWriter" file_name_method="SetFileName"
      supports_parallel="1" label="Abaqus Writer">
      <Documentation short_help="Write the valve as a complete, runnable Abaqus or CalculiX input deck (.inp).">
        Writes nodes, S3R/S4R leaflet shells and T3D2 chordae, every NSET_ / ELSET_ array as a
        set, materials, damping, the cardiac pressure cycle on the ventricular surface,
        supports, contact and steps (a suture step first when the mesh carries
        SutureDisplacement), so that the deck runs with no further editing. The file is written
        atomically. In parallel every rank's piece is gathered to the first rank as raw bytes
        (no text round trip), which writes the deck; with one process nothing is copied.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The valve mesh: leaflets (and chordae) with their set arrays.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The deck to write (.inp).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GatherPieces" command="SetGatherPieces" number_of_elements="1"
        default_values="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>
          In a parallel run, gather every rank's piece to the first rank, which writes the one
          deck. Always on for this proxy; the VTK class alone writes what it is given.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dialect" command="SetDialect" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Abaqus"/>
          <Entry value="1" text="CalculiX"/>
        </EnumerationDomain>
        <Documentation>
          Abaqus: Fung-orthotropic leaflets, general self-contact with friction, explicit (or
          implicit) dynamic steps with mass-proportional damping. CalculiX (ccx 2.20): the same
          mesh, sets, supports and steps with an isotropic hyperelastic substitute, chordae as
          B31 beams and static NLGEOM steps, so that ccx solves it.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LeafletThickness" command="SetLeafletThickness" number_of_elements="1" default_values="0.51">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Leaflet shell thickness, mm. Default 0.51 mm (Gade 2014, section 4.2, after May-Newman and Yin).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1.1e-9">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Density of leaflets and chordae, tonne/mm3. Default 1100 kg/m3 = 1.1e-9 t/mm3 (Gade 2014, section 4.2).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AnteriorFung" command="SetAnteriorFung" number_of_elements="4" default_values="0.005 200 100 20">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Anterior leaflet Fung law W = C/2 (exp(Q) - 1), Q = A1 E11^2 + A2 E22^2 + 2 A3 E11 E22
          (Gade 2014, eqs. 10-12; 1 = circumferential fibre, 2 = radial): C (MPa), A1, A2, A3.
          The porcine fits the thesis used were not available; the default is an assumption
          (small-strain stiffness C A1 = 1 MPa, C A2 = 0.5 MPa). Replace with fitted values.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PosteriorFung" command="SetPosteriorFung" number_of_elements="4" default_values="0.005 150 100 20">
        <DoubleRangeDomain name="range"/>
        <Documentation>Posterior leaflet Fung constants C (MPa), A1, A2, A3. Default: an assumption, as the anterior leaflet with a softer circumferential direction.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FungShearFraction" command="SetFungShearFraction" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>In-plane shear term b1212 of the Abaqus Fung law as a fraction of min(A1, A2); the thesis had no shear data (section 3.5). Assumption.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FungOutOfPlaneFraction" command="SetFungOutOfPlaneFraction" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Out-of-plane terms b3333, b1313, b2323 as a fraction of min(A1, A2), small so the law stays positive definite. Assumption.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BulkToShearRatio" command="SetBulkToShearRatio" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Bulk to small-strain shear modulus ratio that sets the compressibility D of the leaflet laws (nearly incompressible). Assumption.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShellSectionPoints" command="SetShellSectionPoints" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="3" max="15"/>
        <Documentation>Integration points through the shell thickness (Abaqus default 5).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MainChordae" command="SetMainChordae" number_of_elements="3" default_values="40 0.45 4">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>
          Main chordae: Young's modulus (MPa), Poisson's ratio and cross-section area (mm2).
          Area 4 mm2 as in Gade 2014, section 4.2; E and nu are assumptions (linear elastic).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SubChordae" command="SetSubChordae" number_of_elements="3" default_values="40 0.45 4">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>Sub chordae: Young's modulus (MPa), Poisson's ratio and area (mm2). Assumption: as the main chordae.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MassDampingAlpha" command="SetMassDampingAlpha" number_of_elements="1" default_values="100">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Mass-proportional damping alpha (1/s) standing in for the blood, as the thesis did (section 4.2); the value is an assumption.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PeakSystolicPressure" command="SetPeakSystolicPressure" number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Peak systolic transvalvular pressure in mmHg (written in MPa, 1 mmHg = 1.33322e-4 MPa); the usual range is 100-120 mmHg, 120 is the default.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PressureCurve" command="SetPressurePoint" set_number_command="SetNumberOfPressurePoints"
        repeat_command="1" use_index="1" number_of_elements_per_command="2" number_of_elements="12"
        default_values="0 0 0.0073 -0.1 0.5073 -0.1 0.5273 1 0.7273 1 0.8 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          The transvalvular pressure over one cardiac cycle as (time s, fraction of the peak)
          pairs, positive when the ventricle is at the higher pressure. Default: one 0.8 s beat
          with +10 mmHg atrial pressure in diastole and the systolic peak for 0.2 s, after the
          public mitral-valve model alexkaiser/heart_valves (check_pressure_curve.m), scaled so
          that systole is 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryFixity" command="SetBoundaryFixity" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Pinned"/>
          <Entry value="1" text="Encastre"/>
        </EnumerationDomain>
        <Documentation>How the ANNULUS and PAPILLARY_* nodes are held: Pinned (translations) or Encastre (translations and rotations).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FrictionCoefficient" command="SetFrictionCoefficient" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Leaflet-leaflet friction of the penalty self-contact, 0.05 (Gade 2014, section 4.2).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StepProcedure" command="SetStepProcedure" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Explicit"/>
          <Entry value="1" text="Implicit"/>
        </EnumerationDomain>
        <Documentation>Abaqus dialect: explicit dynamic steps (the thesis ran a damped dynamic model) or implicit dynamic steps.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SutureStepTime" command="SetSutureStepTime" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Duration (s) of the suture step that closes the resection, written when the mesh carries SutureDisplacement. Assumption.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CycleStepTime" command="SetCycleStepTime" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Duration (s) of the cardiac-cycle step: one 0.8 s beat, the span of the pressure curve.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ImplicitIncrements" command="SetImplicitIncrements" number_of_elements="3" default_values="1e-4 1e-9 5e-3">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>Implicit steps: initial, minimum and maximum time increment (s). Assumption.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputIntervals" command="SetOutputIntervals" number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="1" max="10000"/>
        <Documentation>Number of field-output intervals per step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CalculixLeafletLaw" command="SetCalculixLeafletLaw" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="NeoHooke"/>
          <Entry value="1" text="Yeoh"/>
        </EnumerationDomain>
        <Documentation>
          CalculiX dialect: isotropic substitute for the Fung law. NeoHooke matches its
          small-strain stiffness; Yeoh adds the Fung law's stiffening (the first three terms of
          an isotropic exponential matched on an equibiaxial membrane path).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CalculixPressureFraction" command="SetCalculixPressureFraction" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>CalculiX dialect: fraction of the peak systolic pressure the static pressure step ramps to.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CalculixLeafletSpring" command="SetCalculixLeafletSpring" number_of_elements="1" default_values="1e-4">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>CalculiX dialect: grounded spring stiffness (N/mm) on each free leaflet node, a static stand-in for the damping. Assumption; 0 removes the springs.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CalculixChordae" command="SetCalculixChordae" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Beams"/>
          <Entry value="1" text="Cables"/>
        </EnumerationDomain>
        <Documentation>
          CalculiX dialect: how the native chordae are written. Beams: B31 beams of a square
          section of the chordae's area, stiff in bending as well. Cables: each chain of chordae
          elements between two junctions (papillary tip, branch node, leaflet node) becomes one
          tension-only SPRINGA of stiffness E A / L once taut, the model ValveClosure solves;
          the chains' interior nodes are held. Neochordae are cables either way.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CalculixProcedure" command="SetCalculixProcedure" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Static"/>
          <Entry value="2" text="DampedDynamic"/>
        </EnumerationDomain>
        <Documentation>
          CalculiX dialect: how the steps are solved. Static: *STATIC NLGEOM steps, each load
          ramped over the step. DampedDynamic: *DYNAMIC steps of unit pseudo-time with
          mass-proportional damping (CalculixMassDamping), which carry the leaflets through
          buckles; the pressure rises over the first half of its step and is held for the
          second, so the motion settles onto the static equilibrium, and the .frd also holds
          the velocities. Automatic (default): for a deck with an annuloplasty ring, the ring
          step and the pressure step damped dynamic (a static step cannot pass the buckling the
          ring causes) and any repair step before the ring static; Static otherwise.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CalculixMassDamping" command="SetCalculixMassDamping" number_of_elements="1" default_values="10000">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>CalculiX dialect: mass-proportional damping alpha (1/s) of the damped dynamic steps, a numerical device over their pseudo-time, not blood. With 1e4 the normal sample's ring deck ends with the damping carrying 0.003 % of the pressure; with 1e6 it still carries more than the whole pressure at the end of the step.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="inp" file_description="Abaqus / CalculiX input deck"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
