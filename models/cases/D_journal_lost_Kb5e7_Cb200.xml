<?xml version="1.0" encoding="UTF-8"?>
<!-- Paper Fig. 10: journal bearing lost, stiffer auxiliary bearings. -->
<rotordrop format="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../rotordrop-model.xsd" title="Case D: journal bearing lost, Kb 5e7 N/m, Cb 200 N*s/m">
  <include file="../paper_rig.xml"/>
  <set path="aux1.stiffness" value="5e7"/>
  <set path="aux3.stiffness" value="5e7"/>
  <set path="aux1.damping" value="200"/>
  <set path="aux3.damping" value="200"/>
  <failure time="0.1" elements="jb"/>
</rotordrop>
