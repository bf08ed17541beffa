// POV-Ray 3.7 twin of scenes/benchmark.sff, written by tests/bench/gen_benchmark.py.
// z is negated (POV-Ray is left-handed). Render: povray +W1920 +H1080 -A +WT1 benchmark.pov
#version 3.7;
#ifndef (FontFile) #declare FontFile = "DejaVuSans.ttf"; #end
global_settings { assumed_gamma 1.0 max_trace_level 1 }
camera { perspective location <27.6, -8, -56> look_at <28.6, -14, -0>
  right x*1920/1080 up y angle 59 }
background { rgb <0.3, 0.4, 0.55> }
light_source { <10.6, 8, -60> color rgb 1 }
polygon { 5, <-200,-200,0>, <200,-200,0>, <200,200,0>, <-200,200,0>, <-200,-200,0>
  translate <28.6, -14, 1>
  pigment { rgb <0.85, 0.82, 0.75> } finish { ambient 0.2 diffuse 0.8 } }
#declare TextFinish = finish { ambient 0.2 diffuse 0.8 }
text { ttf FontFile "The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor jugs! Sphinx of black quartz," 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, 0, 0> }
text { ttf FontFile "judge my vow; how vexingly quick daft zebras jump 0123456789. Prisms: a planar figure extruded along a vector" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -1.25, 0> }
text { ttf FontFile "1983) - text as a primitive. The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -2.5, 0> }
text { ttf FontFile "ugs! Sphinx of black quartz, judge my vow; how vexingly quick daft zebras jump 0123456789. Prisms: a planar fi" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -3.75, 0> }
text { ttf FontFile "ruded along a vector (Kajiya 1983) - text as a primitive. The quick brown fox jumps over the lazy dog. Pack my" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -5, 0> }
text { ttf FontFile "ox with five dozen liquor jugs! Sphinx of black quartz, judge my vow; how vexingly quick daft zebras jump 0123" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -6.25, 0> }
text { ttf FontFile "risms: a planar figure extruded along a vector (Kajiya 1983) - text as a primitive. The quick brown fox jumps" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -7.5, 0> }
text { ttf FontFile "r the lazy dog. Pack my box with five dozen liquor jugs! Sphinx of black quartz, judge my vow; how vexingly qu" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -8.75, 0> }
text { ttf FontFile "ebras jump 0123456789. Prisms: a planar figure extruded along a vector (Kajiya 1983) - text as a primitive. Th" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -10, 0> }
text { ttf FontFile "ick brown fox jumps over the lazy dog. Pack my box with five dozen liquor jugs! Sphinx of black quartz, judge" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -11.25, 0> }
text { ttf FontFile "vexingly quick daft zebras jump 0123456789. Prisms: a planar figure extruded along a vector (Kajiya 1983) - t" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -12.5, 0> }
text { ttf FontFile "s a primitive. The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor jugs! Sphinx of" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -13.75, 0> }
text { ttf FontFile "z, judge my vow; how vexingly quick daft zebras jump 0123456789. Prisms: a planar figure extruded along a vect" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -15, 0> }
text { ttf FontFile "jiya 1983) - text as a primitive. The quick brown fox jumps over the lazy dog. Pack my box with five dozen liq" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -16.25, 0> }
text { ttf FontFile "uor jugs! Sphinx of black quartz, judge my vow; how vexingly quick daft zebras jump 0123456789. Prisms: a plan" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -17.5, 0> }
text { ttf FontFile "re extruded along a vector (Kajiya 1983) - text as a primitive. The quick brown fox jumps over the lazy dog. P" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -18.75, 0> }
text { ttf FontFile "ck my box with five dozen liquor jugs! Sphinx of black quartz, judge my vow; how vexingly quick daft zebras ju" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -20, 0> }
text { ttf FontFile "56789. Prisms: a planar figure extruded along a vector (Kajiya 1983) - text as a primitive. The quick brown fo" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -21.25, 0> }
text { ttf FontFile "jumps over the lazy dog. Pack my box with five dozen liquor jugs! Sphinx of black quartz, judge my vow; how ve" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -22.5, 0> }
text { ttf FontFile "ick daft zebras jump 0123456789. Prisms: a planar figure extruded along a vector (Kajiya 1983) - text as a pri" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -23.75, 0> }
text { ttf FontFile "ive. The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor jugs! Sphinx of black qua" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -25, 0> }
text { ttf FontFile "my vow; how vexingly quick daft zebras jump 0123456789. Prisms: a planar figure extruded along a vector (Kaji" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -26.25, 0> }
text { ttf FontFile "983) - text as a primitive. The quick brown fox jumps over the lazy dog. Pack my box with five dozen liquor ju" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -27.5, 0> }
text { ttf FontFile "of black quartz, judge my vow; how vexingly quick daft zebras jump 0123456789. Prisms: a planar figure extrude" 0.3, 0 pigment { rgb <0.15, 0.3, 0.8> } finish { TextFinish } translate <0, -28.75, 0> }
