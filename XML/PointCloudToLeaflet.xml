<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PointCloudToLeaflet" class="vtkPointCloudToLeaflet" label="Point Cloud To Leaflet">
      <Documentation
        short_help="Mesh the mitral leaflets from an ordered TEE point cloud."
        long_help="Fits C² cubic splines through an ordered diastolic point cloud and resamples them into a structured shell mesh of the leaflets.">
        The input is the cloud traced from 3-D transesophageal echo: CircumferentialPoints columns
        around the annulus, each with R points from the annulus (row 0) to the free edge (row R-1),
        point index c*R + r, in millimetres. A table with x, y, z columns (a CSV file opened in
        ParaView) or any point set is accepted, in any pose (probe or scanner coordinates). Each
        column gets a natural cubic spline, each node row a periodic cubic spline around the
        annulus (chord-length parameters). The valve frame (origin at the annulus centroid, +z
        from the ventricle to the atrium, +x toward the anterior annulus midpoint) and the two
        commissures are found from the data. The output stays in the input's coordinates and
        carries the node sets NSET_ANNULUS and NSET_FREE_EDGE, the element sets ELSET_ANTERIOR,
        ELSET_POSTERIOR and ELSET_A1 to ELSET_P3, the material axes FiberDirection and
        CrossFiberDirection, and as field data ValveFrame (4x4, input to valve coordinates),
        CommissureAngles, AnteriorArcDegrees, TraceResidual, TraceNoise, the annulus and free-edge perimeters,
        the leaflet area, MinimumAngle and MaximumAspectRatio. Element normals point to the
        ventricular side.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Documentation>
          The ordered point cloud: a point set, or a table with numeric columns x, y and z (mm).
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="CircumferentialPoints" command="SetCircumferentialPoints"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Number of columns C of the input cloud, i.e. traced points around the annulus in each
          row (at least 8). The number of rows is the point count divided by C (at least 4).
          0 (Auto, the default) reads C and R from the order of the points: inside a column the
          points step from the annulus to the free edge, between columns they jump back to the
          annulus, a step at least 1.5 times the longest step of the columns on either side. The
          count found is reported as field data InferredColumns, InferredRows and
          ColumnJumpRatio; when no count, or more than one, shows that pattern (unordered
          points, a point count with no C x R factorisation) the filter says so and gives an
          empty output: then set C here.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CircumferentialResolution" command="SetCircumferentialResolution"
        number_of_elements="1" default_values="120">
        <IntRangeDomain name="range" min="8" max="8000"/>
        <Documentation>
          Nodes around the annulus in the output mesh (and therefore on the free edge, where the
          chordae insert). With NodePlacement TracedPoints, a whole multiple of
          CircumferentialPoints reproduces every traced column exactly.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RadialResolution" command="SetRadialResolution"
        number_of_elements="1" default_values="15">
        <IntRangeDomain name="range" min="2" max="2000"/>
        <Documentation>
          Node rows from the annulus to the free edge in the output mesh. With NodePlacement
          TracedPoints, a value m*(R-1)+1 reproduces every traced row exactly.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ElementType" command="SetElementType"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Triangle"/>
          <Entry value="1" text="Quad"/>
        </EnumerationDomain>
        <Documentation>
          Shell element shape: Triangle (two per grid quad, split along the diagonal that gives
          the larger smallest angle; exported as S3R) or Quad (exported as S4R).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AnteriorArc" command="SetAnteriorArc"
        number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="1" max="359"/>
        <Documentation>
          Degrees of the annulus occupied by the anterior leaflet, centred on column 0, used when
          CommissureDetection is off or cannot find the commissures (nearly flat leaflet
          heights). Each leaflet's arc is divided into thirds for the Carpentier segments A1-A3
          and P1-P3; segment 1 lies on the +theta side (the anterolateral commissure).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CommissureDetection" command="SetCommissureDetection"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Locate both commissures from the data: the leaflets are lowest where they meet, so the
          commissures are the two deepest, well separated minima of the traced column lengths
          around the annulus (a point where a column turns back, a fold at the free edge, is not
          counted), refined between columns where the two sides of the notch meet. The
          anterior leaflet is the arc between them that holds column 0; the segments are thirds of
          each arc. When the heights are nearly flat (the shallower notch less than 20 % below the
          lower leaflet's tallest column) a warning says so and AnteriorArc is used.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Smoothing" command="SetSmoothing"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Weight of the smoothing of the traced grid before the splines (dimensionless: a quarter
          of it on the squared third differences along columns and rows, against the squared
          distances to the traced points, so that a curved leaflet does not shrink). 0 interpolates every traced point exactly, as the thesis did; 0.1 to 1
          remove tracing noise and the small folds it makes near the free edge. TraceResidual
          (field data) reports the largest distance from a traced point to the surface, and
          TraceNoise the tracing noise estimated from the cloud (mm). At 0 the filter warns when
          that noise exceeds a tenth of the point spacing, where it roughens the leaflet.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NodePlacement" command="SetNodePlacement"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Graded"/>
          <Entry value="1" text="TracedPoints"/>
        </EnumerationDomain>
        <Documentation>
          Where the nodes go on the spline surface. Graded (default): evenly along each column,
          and around the annulus with a spacing that grows with the local leaflet height (as its
          3/4 power), so that elements keep about the same shape on the tall anterior leaflet and
          in the short commissures, on evenly or unevenly traced columns; cells still poorly
          shaped are relaxed on the surface. TracedPoints: evenly in the cloud's index space, as
          the thesis did; whole refinements then keep every traced point as a node.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
