<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ValveClosure" class="vtkValveClosure" label="Valve Closure">
      <Documentation
        short_help="Close the valve under systolic pressure, with leaflet contact, and measure coaptation, regurgitant orifice and prolapse."
        long_help="A fast quasi-static closure of the leaflet and chordae model: does the valve, or the repair, close?">
        The leaflets are nonlinear membranes with the deck's Fung law (thesis eqs. 10-12, in
        each element's FiberDirection / CrossFiberDirection frame) times the thickness, with a
        small bending stiffness; the chordae are tension-only cables; the annulus and the
        papillary tips are held. Prescribed motions left by repair filters (SutureDisplacement,
        AnnulusDisplacement, StitchDisplacement) are applied first, then the pressure rises on
        the ventricular face, as a follower load, in LoadSteps increments, with contact keeping
        the leaflets one thickness apart. Leaflet tissue above the annulus plane whose
        ventricular face looks toward the atrium (an everted, flail scallop) has atrial blood on
        both faces and sheds the pressure: from 17 degrees above the plane, all of it looking
        straight up, in the free half of the leaflet. Each increment is a time step valued by its pressure
        in mmHg: play the closure with the VCR controls. Output 0 is the closed valve with point
        arrays Displacement, ContactGap and Coapted and cell arrays MembraneStress,
        MembraneStrain and ChordForce; output 1 is a table of CoaptationArea, CoaptationLength,
        CoaptationHeightMin / Mean / Max, RegurgitantOrificeArea, tenting and billow,
        FreeEdgeHeight, ProlapseHeightA1 to P3 (above the annulus's anterior-posterior hinge chord in each
        long-axis slice, as in Valve Metrics), MaxMembraneStress, MaxChordForce and the solver state
        (Converged, PressureReached, Iterations, ResidualNorm, SolveTime). A valve that cannot
        reach equilibrium keeps its last state, with Converged 0 and a warning naming the
        pressure reached.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>
          A valve with chordae (Chordae Generator's output), intact or after any repair filter.
          It needs NSET_ANNULUS; without chordae the leaflets evert (a warning says so).
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="PeakPressure" command="SetPeakPressure"
        number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="1" max="300"/>
        <Documentation>
          Peak transvalvular (ventricle minus atrium) pressure in mmHg, the last time step.
          120 mmHg is the upper end of the usual 100-120 mmHg systolic range (Gade 2014,
          section 2.4, quotes about 110 mmHg).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LoadSteps" command="SetLoadSteps"
        number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="1" max="200"/>
        <Documentation>
          Equal pressure increments from 0 to PeakPressure; each is a time step.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaterialLaw" command="SetMaterialLaw"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fung"/>
          <Entry value="1" text="Yeoh"/>
        </EnumerationDomain>
        <Documentation>
          Fung: the thesis's anisotropic law with the Abaqus deck's constants. Yeoh: the
          isotropic substitute the CalculiX deck uses, for side-by-side runs with ccx. Both take
          their constants from the same definition as the deck writer.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ChordaeRestLength" command="SetChordaeRestLength"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Traced"/>
          <Entry value="1" text="Systolic"/>
        </EnumerationDomain>
        <Documentation>
          Rest length of the native chordae. Systolic (default): a valve traced open holds its
          chordae at their diastolic span, too short for it to close; each chord is lengthened
          where needed to reach its insertion's estimated systolic position, on the leaflet laid
          flat in the annulus plane toward the opposite annulus, meeting the other leaflet in
          proportion to their lengths. Traced: the meshed lengths (e.g. for a valve traced
          closed, or chordae measured in the patient). Neochordae keep their own length.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LeafletThickness" command="SetLeafletThickness"
        number_of_elements="1" default_values="0.51">
        <DoubleRangeDomain name="range" min="0.01" max="5"/>
        <Documentation>
          Leaflet thickness in mm (0.51 mm: Gade 2014 section 4.2, after May-Newman and Yin
          1995): the membrane's thickness and the distance contact keeps between leaflets.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
        number_of_elements="1" default_values="30000">
        <IntRangeDomain name="range" min="1" max="10000000"/>
        <Documentation>
          Iteration cap per load increment; an increment that does not converge within it ends
          the solve at the last converged pressure.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance"
        number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="1e-9" max="1"/>
        <Documentation>
          Convergence criterion: the out-of-balance force norm over the free nodes relative to the
          norm of the nodal pressure loads. At 0.01 every node of the default model lies within
          0.02 mm of the solution at 1e-4.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContactStiffness" command="SetContactStiffness"
        number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          Scale of the contact penalty stiffness (1 = the default), which follows the pressure of
          each load step; larger keeps the leaflets closer to exactly one thickness apart at the
          cost of more iterations.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BendingStiffness" command="SetBendingStiffness"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          Bending rigidity of the leaflets as a multiple of the plate rigidity M h^3 / 12 of
          each leaflet's own law (M its small-strain modulus, 0.75 MPa for the default anterior
          leaflet; h the thickness); 0 switches bending off, and the leaflets may crumple. The
          default 0.1 gives the pre-transitional stiffness of excised anterior leaflets
          (0.06-0.09 MPa, Krishnamurthy et al., J Biomech 2009), the regime a bent leaflet's
          still-crimped fibres are in. At 1 the folds at the commissures cannot close (a bend
          radius of about 0.8 mm at 120 mmHg) and leave two slits: 1.9 mm2 of orifice on the
          normal sample against 0.01 mm2 at 0.1 (README, Valve closure).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoaptationTolerance" command="SetCoaptationTolerance"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>
          A leaflet node counts as coapted (Coapted = 1) when its ContactGap, the distance to the
          opposing leaflet surface minus the thickness, is at most this many mm. ContactGap is
          NaN where no opposing surface lies within two thicknesses.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The load increments' pressures (mmHg), as time steps.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Closed Valve" index="0"/>
      <OutputPort name="Closure Measures" index="1"/>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
        <View type="RenderView" port="0"/>
        <View type="SpreadSheetView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
