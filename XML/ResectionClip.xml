<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ResectionClip" class="vtkResectionClip" label="Resection Clip">
      <Documentation
        short_help="Quadrangular (box) or triangular (two planes) leaflet resection, with the suture pairs computed."
        long_help="Cuts leaflet tissue away through the elements, leaving straight cut edges, and pairs the two cut edges for the suture step.">
        Quadrangular resection removes the tissue inside an oriented box; triangular resection
        removes the wedge of tissue on the positive side of both planes (Gade 2014, section 3.4).
        New nodes lie exactly on the cutting faces; a cut passing close to a node moves the node
        onto the face instead of leaving a sliver. The two cut edges become NSET_CUT_EDGE_1 and
        NSET_CUT_EDGE_2, get equal node counts (nodes are inserted on the shorter side) and are
        paired in order from the free edge; the point vector SutureDisplacement moves each pair
        to its midpoint, which also closes the annulus gap of a quadrangular resection. The
        annulus beside that gap shortens with it (annular plication): NSET_PLICATION and the point
        vector PlicationDisplacement share each cut end's motion along the kept annulus by arc
        length, falling to zero at the first commissure. Chordae
        whose group lost an attachment are removed; apply Chordae Generator again after the cut.
        The second output is the removed tissue.
      </Documentation>
      <OutputPort name="Repaired Leaflet" index="0"/>
      <OutputPort name="Removed Tissue" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>A leaflet mesh, with or without chordae.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Technique" command="SetTechnique" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Quadrangular"/>
          <Entry value="1" text="Triangular"/>
        </EnumerationDomain>
        <Documentation>
          Quadrangular: remove the tissue inside the box (posterior leaflet prolapse). Triangular:
          remove the wedge between two planes (anterior leaflet).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Segment" command="SetSegment" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom"/>
          <Entry value="1" text="A1"/>
          <Entry value="2" text="A2"/>
          <Entry value="3" text="A3"/>
          <Entry value="4" text="P1"/>
          <Entry value="5" text="P2"/>
          <Entry value="6" text="P3"/>
        </EnumerationDomain>
        <Documentation>
          Custom: cut with the box or the planes below (and their widgets). A1 ... P3: place the
          resection on that Carpentier segment, found in the valve frame from the detected
          commissures (each leaflet's arc in thirds), so that it moves with the valve.
          Quadrangular: the strip SegmentWidth wide, parallel to the radial plane through the
          segment's middle, from the free edge to the annulus. Triangular: a wedge from the leaflet
          node nearest the point a quarter of the way from the annulus to the free edge, its base
          SegmentWidth wide across the free edge. A preset removes tissue of its own leaflet only
          (ELSET_ANTERIOR), also on a closed valve whose leaflets meet off the axis. The box and
          plane properties are then not used.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SegmentWidth" command="SetSegmentWidth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="40"/>
        <Documentation>
          Width (mm) of a segment preset's strip, or of its wedge's base at the free edge. 0:
          half the segment's annulus arc length (about 8 mm for P2 of a 30 mm annulus).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Segment" value="0" inverse="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoxCenter" command="SetBoxCenter" number_of_elements="3" default_values="-12 0 -3">
        <DoubleRangeDomain name="range"/>
        <Documentation>Centre of the resection box (mm).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoxSize" command="SetBoxSize" number_of_elements="3" default_values="12 8 30">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>Edge lengths of the resection box along its own axes (mm).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoxRotation" command="SetBoxRotation" number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="-360 -360 -360" max="360 360 360"/>
        <Documentation>
          Rotation of the box about its centre, degrees about x, y and z, applied in ParaView's
          order (the matrix Rz Rx Ry, as for the box widget and actor orientation).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseReferenceBounds" number_of_elements="1" default_values="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Fixed: the box widget works on the unit box centred on the origin.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ReferenceBounds" number_of_elements="6" default_values="-0.5 0.5 -0.5 0.5 -0.5 0.5" panel_visibility="never">
        <DoubleRangeDomain name="range"/>
        <Documentation>
          Fixed unit box, so that the widget's position, scale and rotation read as the box centre,
          edge lengths and rotation.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Plane1Origin" command="SetPlane1Origin" number_of_elements="3" default_values="10 0 -8">
        <DoubleRangeDomain name="range"/>
        <Documentation>A point of the first cutting plane (mm).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Plane1Normal" command="SetPlane1Normal" number_of_elements="3" default_values="0.153 -0.940 -0.306">
        <DoubleRangeDomain name="range"/>
        <Documentation>Normal of the first plane; it points into the tissue to remove.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Plane2Origin" command="SetPlane2Origin" number_of_elements="3" default_values="10 0 -8">
        <DoubleRangeDomain name="range"/>
        <Documentation>A point of the second cutting plane (mm).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Plane2Normal" command="SetPlane2Normal" number_of_elements="3" default_values="0.153 0.940 -0.306">
        <DoubleRangeDomain name="range"/>
        <Documentation>Normal of the second plane; it points into the tissue to remove.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SnapTolerance" command="SetSnapTolerance" number_of_elements="1" default_values="0.35">
        <DoubleRangeDomain name="range" min="0" max="0.49"/>
        <Documentation>
          When a cut crosses an edge within this fraction of the edge's length from one of its
          nodes, that node moves onto the cutting face instead (no sliver elements). 0 disables it.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Resection Box" panel_widget="InteractiveBox">
        <Property function="Position" name="BoxCenter"/>
        <Property function="Rotation" name="BoxRotation"/>
        <Property function="Scale" name="BoxSize"/>
        <Property function="UseReferenceBounds" name="UseReferenceBounds"/>
        <Property function="ReferenceBounds" name="ReferenceBounds"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="0"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Cutting Plane 1" panel_widget="InteractivePlane">
        <Property function="Origin" name="Plane1Origin"/>
        <Property function="Normal" name="Plane1Normal"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="1"/>
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Cutting Plane 2" panel_widget="InteractivePlane">
        <Property function="Origin" name="Plane2Origin"/>
        <Property function="Normal" name="Plane2Normal"/>
        <Property function="Input" name="Input"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Technique" value="1"/>
        </Hints>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
