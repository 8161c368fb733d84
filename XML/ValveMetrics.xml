<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ValveMetrics" class="vtkValveMetrics" label="Valve Metrics">
      <Documentation
        short_help="Tabulate the measures a valve modeler reports (annulus, leaflets, chordae, resection, mesh quality)."
        long_help="One row per measure: name, value and unit, for the spreadsheet view or a CSV export.">
        Works on any mesh of the chain, in the valve frame. Annulus perimeter, anteroposterior
        diameter (A2 at theta 0 to the posterior annulus at 180 degrees), commissural diameter
        (between the annulus points at the two commissures), sphericity index, commissure
        angles, annular height
        (saddle), projected annulus area, free-edge perimeter, leaflet areas (total, anterior,
        posterior, A1 to P3), chord count and min / mean / max chord length, cut-edge lengths,
        node and element counts, minimum element angle and maximum aspect ratio (longest over
        shortest edge). Then the closure measures of the mesh as it stands, the same rows from
        the same code as Valve Closure's table: CoaptationArea, CoaptationLength,
        CoaptationHeightMin / Mean / Max, RegurgitantOrificeArea, TentingHeight, TentingVolume,
        BillowHeight, BillowVolume, FreeEdgeHeight and ProlapseHeightA1 to P3 (tenting and the volumes against
        the least-squares annulus plane; billow and prolapse heights above the annulus as the
        long-axis view takes it: in the slice through the point across the intercommissural
        line, above the chord joining that slice's anterior and posterior hinges). On a
        CalculiX result, apply Warp By Vector with its Displacement first. Rows
        whose sets are absent are left out.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>A valve mesh from any MitralKit filter.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="LeafletThickness" command="SetLeafletThickness"
        number_of_elements="1" default_values="0.51">
        <DoubleRangeDomain name="range" min="0.01" max="5"/>
        <Documentation>
          Leaflet thickness in mm for the closure measures (0.51 mm: Gade 2014 section 4.2):
          leaflet surfaces closer than it touch, and each leaflet's shadow seen from the atrium
          is widened by half of it.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
