<?xml version="1.0" encoding="UTF-8"?>
<!-- Paper case A (Fig. 7): the AMBs fail at 0.1 s, the journal bearing stays
     active. The paper gives no Kb/Cb for this case; we use the softer set. -->
<rotordrop format="1" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="../rotordrop-model.xsd" title="Case A: journal bearing active, Kb 1e7 N/m, Cb 200 N*s/m">
  <include file="../paper_rig.xml"/>
  <set path="aux1.damping" value="200"/>
  <set path="aux3.damping" value="200"/>
</rotordrop>
