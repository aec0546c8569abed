<?xml version="1.0" encoding="UTF-8"?>
<!-- Paper Fig. 9: journal bearing lost, the base's Kb and Cb. -->
<rotordrop format="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../rotordrop-model.xsd" title="Case C: journal bearing lost, Kb 1e7 N/m, Cb 1000 N*s/m">
  <include file="../paper_rig.xml"/>
  <failure time="0.1" elements="jb"/>
</rotordrop>
