<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ChordaeGenerator" class="vtkChordaeGenerator" label="Chordae Generator">
      <Documentation
        short_help="Add main and sub chordae tendineae (truss elements) from the papillary tips to the free edge."
        long_help="Generates the suspension system of the mitral valve as line (truss) elements sharing nodes with the leaflet.">
        The free edge (NSET_FREE_EDGE) is walked in order, piece by piece. Each run of
        MainChordGroupSize consecutive free-edge nodes gets one main chord, from its middle node
        straight to the nearer papillary tip, and a sub chord from the main chord's branch node
        to every other node of the run: every free-edge node receives exactly one chord. Each
        chord has ElementsPerChord equal elements. At 120 free-edge nodes and the defaults this
        gives 24 main and 96 sub chordae, 720 elements (as in Gade 2014, section 3.3.2).
        Chordae already in the input are replaced. The output adds ELSET_CHORDAE_MAIN,
        ELSET_CHORDAE_SUB, NSET_PAPILLARY_1 and NSET_PAPILLARY_2 and passes every other set on.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="free_edge" attribute_type="point" number_of_components="1"/>
        <Documentation>
          A leaflet mesh carrying the node set NSET_FREE_EDGE (from Point Cloud To Leaflet,
          Resection Clip or any later filter).
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="AutoPlacePapillaryMuscles" command="SetAutoPlacePapillaryMuscles"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Estimate both papillary tips in the valve frame (ValveFrame and CommissureAngles from
          Point Cloud To Leaflet): below each detected commissure, at 60 % of that commissure's
          radius and 30 % of the posterior annulus radius toward the posterior, at the depth below
          the annulus plane where the mean distance to the free-edge nodes the tip serves is 22 mm
          (the papillary tip to leaflet distance, 22 +- 5 mm, Gade 2014 section 2.1.3). Should any
          chord then pass through the leaflet (a wide, dilated annulus), both tips are brought
          toward the valve axis in steps of 10 % until none does; CrossingChordCount (field data)
          reports what remains. The tips move with the valve when the cloud is moved. Turn off to
          place the tips yourself with Papillary Muscle 1 and 2; setting a tip position does
          not turn this off (from Python set AutoPlacePapillaryMuscles=0 as well), so a saved
          state restores exactly what was chosen.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PapillaryMuscle1" command="SetPapillaryMuscle1"
        number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Tip of the anterolateral papillary muscle (mm), on the +theta side (the commissure at
          +90 degrees). Used only when AutoPlacePapillaryMuscles is off (setting it does not
          turn that off); drag the handle in the view.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="AutoPlacePapillaryMuscles" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PapillaryMuscle2" command="SetPapillaryMuscle2"
        number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Tip of the posteromedial papillary muscle (mm), on the -theta side. Used only when
          AutoPlacePapillaryMuscles is off (setting it does not turn that off); drag the handle
          in the view.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="AutoPlacePapillaryMuscles" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="MainChordGroupSize" command="SetMainChordGroupSize"
        number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="50"/>
        <Documentation>
          Consecutive free-edge nodes served by one main chord; the main chord leaves the middle
          node of the run, the other nodes get sub chordae. A shorter last run takes the rest.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ElementsPerChord" command="SetElementsPerChord"
        number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Straight, equal-length truss elements (VTK_LINE, exported as T3D2) per chord.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BranchFraction" command="SetBranchFraction"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="0.99"/>
        <Documentation>
          Where the sub chordae leave the main chord, as a fraction of its length from the
          leaflet. The branch is the main chord's node nearest to it, so no element is split.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Papillary Muscle 1" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="PapillaryMuscle1"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="AutoPlacePapillaryMuscles" value="0"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Papillary Muscle 2" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="PapillaryMuscle2"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="AutoPlacePapillaryMuscles" value="0"/>
        </Hints>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
