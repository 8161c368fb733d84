<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Annuloplasty" class="vtkAnnuloplasty" label="Annuloplasty">
      <Documentation
        short_help="Ring annuloplasty: a D-shaped complete ring or posterior band, and the prescribed motion of the annulus onto it."
        long_help="Places an annuloplasty ring of the label size (or of the size chosen after Carpentier's rule) in the valve frame and moves the annulus nodes onto it.">
        The ring has the proportions of the Carpentier-Edwards Physio II ring (anteroposterior
        diameter 3/4 of the label size, the commissural width), a straight anterior side between
        the trigones and, for a saddle ring, a height of 15 % of the commissural width, high at
        A2 and P2. It lies in the least-squares annulus plane, centred on the annulus, its
        straight side toward A2. The anterior and posterior annulus arcs between the commissures
        are mapped onto the ring's arcs by arc length; a posterior band holds only the posterior
        arc. The point vector AnnulusDisplacement (mm) is that motion (zero on the other nodes),
        the prescribed motion that Valve Closure and the deck writers apply. After a resection
        the ring is placed on the annulus as the suture and annular plication leave it, and
        AnnulusDisplacement is each annulus node's whole motion, theirs included. The suture line
        follows the ring: each side of the cut moves beyond the suture by a share of the ring's
        motion at its upper end that falls to zero at the free edge; those nodes form
        NSET_ANNULUS_SUTURE_LINE and carry their whole motion in AnnulusDisplacement. The field data give
        RingSize and the annulus after the ring (AnnulusPerimeterAfterRing,
        AnteroposteriorDiameterAfterRing, CommissuralDiameterAfterRing). The second output is the
        ring as a tube.
      </Documentation>
      <OutputPort name="Valve" index="0"/>
      <OutputPort name="Ring" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>
          A leaflet mesh from Point Cloud To Leaflet, with or without chordae or a resection, with
          its NSET_ANNULUS nodes.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="RingType" command="SetRingType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Complete"/>
          <Entry value="1" text="PosteriorBand"/>
        </EnumerationDomain>
        <Documentation>
          Complete: a closed ring over the whole annulus. PosteriorBand: an open band from
          commissure to commissure over the posterior annulus; the anterior annulus does not move.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RingShape" command="SetRingShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Saddle"/>
          <Entry value="1" text="Flat"/>
        </EnumerationDomain>
        <Documentation>
          Saddle: the ring rises toward the atrium at A2 and P2 and falls at the commissures, by
          15 % of its commissural width in all. Flat: the ring lies in the annulus plane.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoSize" command="SetAutoSize" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Choose the size as the surgeon does with Carpentier's sizers: the smaller of the size
          whose intertrigonal distance matches the valve's (trigones estimated on the anterior
          annulus arc) and the size whose anteroposterior diameter matches the anterior leaflet's
          height, rounded to a label. RingSize is then ignored; the size used is the field data RingSize.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RingSize" command="SetRingSize" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="24" max="40"/>
        <Documentation>
          Ring label size (mm), the ring's commissural width: 24 to 40 in 2 mm steps. Used when
          AutoSize is off; another value is an error.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutoSize" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TubeRadius" command="SetTubeRadius" number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="0.05" max="10"/>
        <Documentation>Radius (mm) of the ring tube shown in the second output.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Mitral Valve"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
