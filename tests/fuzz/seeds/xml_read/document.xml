<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE bml [ <!ELEMENT bml ANY> ]>
<!-- a comment -->
<bml id="bml1" xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:ext='urn:ext'>
  <speech id="s1"><text>Fish &amp; chips<sync id="a"/><![CDATA[ <raw> ]]>&#233;&#xE9;</text></speech>
  <?pi data?>
  <ext:faceFacs au="1" amount="0.8&#10;"/>
</bml>
