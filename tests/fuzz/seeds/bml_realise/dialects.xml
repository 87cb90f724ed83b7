<act><participant id="brad"/>
<bml id="a" xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:ext="http://www.bml-initiative.org/bml/coreextensions-1.0">
  <speech id="s1" language="english"><text>Hello <sync id="w"/>world, <break time="300ms"/> how <mark name="m"/>are you?</text></speech>
  <faceLexeme id="f" lexeme="RAISE_BROWS" start="s1:w" end="s1:end" amount="0.7"/>
  <ext:faceFacs id="x" au="12" side="LEFT" amount="0.5" start="s1:m-0.2" end="f:end+0.1"/>
  <head id="h" lexeme="SHAKE" repetition="2" start="s1:w" end="s1:w+1.0"/>
  <gaze id="g" target="camera" offsetDirection="UPLEFT" offsetAngle="40" influence="HEAD" ready="s1:start"/>
  <face id="gr" start="-0.5" end="2"><lexeme lexeme="joy"/></face>
  <face id="sb" type="facs" au="4" amount="0.3"/>
  <gesture id="beat" lexeme="BEAT" stroke="s1:w"/>
</bml>
<bml id="b" xmlns:bmla="http://www.asap-project.org/bmla" bmla:appendAfter="a" bmla:interrupt="z">
  <head id="n" lexeme="Down_Aside_Right" start="0.2" end="0.8"/>
  <gazeShift id="gs" offsetDirection="DOWN" offsetAngle="20" modality="TORSO"/>
</bml>
</act>
