<?xml version="1.0" encoding="UTF-8"?>
<!-- Paper Fig. 8: the AMBs and the journal bearing's fluid film fail at 0.1 s;
     the shaft may then touch the journal bore (jb_bore). -->
<rotordrop format="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../rotordrop-model.xsd" title="Case B: journal bearing lost, Kb 1e7 N/m, Cb 200 N*s/m">
  <include file="../paper_rig.xml"/>
  <set path="aux1.damping" value="200"/>
  <set path="aux3.damping" value="200"/>
  <failure time="0.1" elements="jb"/>
</rotordrop>
