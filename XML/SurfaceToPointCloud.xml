<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SurfaceToPointCloud" class="vtkSurfaceToPointCloud" label="Surface To Point Cloud">
      <Documentation
        short_help="Sample a segmented leaflet surface into the ordered point cloud of Point Cloud To Leaflet."
        long_help="Cuts a leaflet surface (e.g. exported from 3D Slicer) column by column from the annulus curve to the free edge and outputs the ordered C x R point cloud.">
        Input is the leaflet surface (one or more polygonal surfaces: STL, PLY, OBJ, VTK, VTP;
        an unstructured grid gives its outer surface), and Annulus the annulus curve (a polyline
        or ordered points, e.g. a Slicer Markups Reader output) in the same coordinates. Column c
        is the surface's cut by the plane through the valve axis (the normal of the annulus
        plane through the annulus centroid) at angle 2 pi c / C from column 0, followed from the
        annulus to the first surface boundary (the free edge), edge shared by three surfaces, or
        valley where the leaflets of a closed valve meet (the coaptation line); its
        RadialPoints points are evenly spaced along it by arc length and lie on the surface. In
        a closed valve the leaflet that covers the valve axis has its columns matched in order
        to the coaptation line between the commissures; next to a commissure, where that
        leaflet's free edge runs along the planes, a column whose plane passes more than 5 % of
        the mean annulus radius beside its end goes the shortest way over the surface to it
        instead. Point index c*R + r, r = 0 on the
        annulus, columns counter-clockwise seen from the atrium (the side of the annulus plane
        away from the leaflets), column 0 in the middle of the arc of longest columns (the
        anterior leaflet). The output is in the input coordinates; feed it to Point Cloud To
        Leaflet with the same CircumferentialPoints.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="AddInputConnection"
        clean_command="RemoveAllSurfaceInputs" multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>
          The segmented leaflet surface: one surface with both leaflets, or several (e.g. the
          anterior and the posterior leaflet), in mm. It must be open: its boundary is the
          annulus and the free edge.
        </Documentation>
      </InputProperty>
      <InputProperty name="Annulus" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>
          The annulus curve around the surface: its longest polyline, or its points in order
          when it has no lines (at least 3 points), in the surface's coordinates.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="CircumferentialPoints" command="SetCircumferentialPoints"
        number_of_elements="1" default_values="36">
        <IntRangeDomain name="range" min="8" max="1000"/>
        <Documentation>
          Number of columns C of the output cloud around the annulus, evenly spaced in angle
          about the valve axis. Use the same value in Point Cloud To Leaflet.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RadialPoints" command="SetRadialPoints"
        number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="4" max="1000"/>
        <Documentation>
          Number of points R of each column, from the annulus (row 0) to the free edge (row R-1),
          evenly spaced by arc length along the surface.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AnnulusTolerance" command="SetAnnulusTolerance"
        number_of_elements="1" default_values="2.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Distance (mm) from the surface boundary beyond which an annulus point is reported with
          a warning. The columns always start on the surface boundary nearest the curve.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
