<bml id="b"><speech id="s"><text>Right now  is the open sewer.</text></speech></bml>
