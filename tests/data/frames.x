xof 0303txt 0032

// One triangle (0,0,0) (1,0,0) (0,1,0) inside two frames: the outer one translates by
// (10,0,0), the inner one scales by 2. DirectX writes matrices for row vectors, so the
// translation is the last row.
Frame Outer {
  FrameTransformMatrix {
    1.0, 0.0, 0.0, 0.0,
    0.0, 1.0, 0.0, 0.0,
    0.0, 0.0, 1.0, 0.0,
    10.0, 0.0, 0.0, 1.0;;
  }
  Frame Inner {
    FrameTransformMatrix {
      2.0, 0.0, 0.0, 0.0,
      0.0, 2.0, 0.0, 0.0,
      0.0, 0.0, 2.0, 0.0,
      0.0, 0.0, 0.0, 1.0;;
    }
    Mesh Triangle {
      3;
      0.0; 0.0; 0.0;,
      1.0; 0.0; 0.0;,
      0.0; 1.0; 0.0;;
      1;
      3; 0, 1, 2;;
    }
  }
}
