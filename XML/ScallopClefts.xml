<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ScallopClefts" class="vtkScallopClefts" label="Scallop Clefts">
      <Documentation
        short_help="Cut the indentations between P1, P2 and P3 into the leaflet mesh as slits from the free edge."
        long_help="The posterior leaflet's scallops separated by clefts, so that a scallop whose chordae are cut (Chordae Edit) can flail on its own.">
        The posterior leaflet's indentations separate its three scallops; in myxomatous disease
        they often reach half the depth of the leaflet or more. This filter cuts one slit along
        each boundary between P1 and P2 and between P2 and P3 (the Carpentier sets ELSET_P1 ...
        P3), from the free edge toward the annulus for Cleft Depth of the leaflet's height
        there: every node on a cleft but its apex gets a coincident copy that P2's elements
        take, so P2 is joined to P1 and P3 only above the clefts. Chordae keep the original
        nodes. The copies follow the input's nodes with their originals' point arrays; the point
        set NSET_CLEFT marks both sides of each cleft. Field data CleftCount, CleftLength (mm),
        CleftDepth and CleftNodeCount. Use it on the leaflet (before Chordae Generator) or on a
        valve with chordae, before Chordae Edit, Valve Closure and the deck writers.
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
          A leaflet mesh (Point Cloud To Leaflet) or a valve with chordae, with the sets
          ELSET_P1, ELSET_P2, ELSET_P3 and NSET_FREE_EDGE.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="CleftDepth" command="SetCleftDepth" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.05" max="0.95"/>
        <Documentation>
          Depth of each cleft as a fraction of the leaflet's height along it, counted in mesh
          edges from the free edge (0.5, the default: the half depth that defines a cleft-like
          indentation on 3-D echocardiography).
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
