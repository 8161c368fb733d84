<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SlicerMarkupsReader" class="vtkSlicerMarkupsReader" label="Slicer Markups Reader">
      <Documentation
        short_help="Read a 3D Slicer markups file (.mrk.json): a curve, closed curve or point list."
        long_help="Reads the control points of one markup of a Slicer .mrk.json file, e.g. the annulus curve traced in SlicerHeart, as points with a polyline and their labels.">
        The file is Slicer's markups JSON: a list of markups, each with a type, a coordinate
        system (LPS or RAS), units and control points. The reader takes the first curve, closed
        curve or point list (or the markup chosen by MarkupIndex) and outputs its defined control
        points in order, in millimetres, with one polyline through them (closed for a closed
        curve; a point list gets one vertex per point), the point array Label, and the field data
        MarkupType, MarkupName, CoordinateSystem and MarkupIndex. Points whose position is
        undefined are skipped. The coordinates are converted to OutputCoordinateSystem; LPS
        (the default) matches the models (STL, OBJ) that Slicer 4.11 and later export. Planes,
        lines, angles and ROIs are refused with an error that names the type.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The Slicer markups file (.mrk.json).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MarkupIndex" command="SetMarkupIndex"
        number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="100000"/>
        <Documentation>
          Index of the markup to read in the file's markups list (0 is the first). -1 reads the
          first curve, closed curve or point list in the file.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputCoordinateSystem" command="SetOutputCoordinateSystem"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LPS"/>
          <Entry value="1" text="RAS"/>
        </EnumerationDomain>
        <Documentation>
          Coordinate system of the output points, whatever the file uses: LPS (left, posterior,
          superior; what Slicer writes models and markups in since 4.11) or RAS (right, anterior,
          superior; Slicer's internal system). RAS = (-x, -y, z) of LPS. Choose the system of the
          surface you combine the curve with.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="mrk.json" file_description="3D Slicer Markups"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
