xof 0303txt 0032

// A unit cube centred on the origin, written by hand in DirectX's text format.
// The frame's matrix turns it 30 degrees about z. DirectX matrices act on row vectors,
// so a rotation is written transposed and a translation would go in the last row.
// Faces list their corners so that (b - a) x (c - a) points out of the cube; DirectX is
// left-handed and Assimp mirrors z and flips the winding on reading, which keeps the
// faces pointing out and leaves this z-symmetric cube where it was.

Frame Cube {
  FrameTransformMatrix {
     0.866025, 0.500000, 0.000000, 0.000000,
    -0.500000, 0.866025, 0.000000, 0.000000,
     0.000000, 0.000000, 1.000000, 0.000000,
     0.000000, 0.000000, 0.000000, 1.000000;;
  }

  Mesh CubeMesh {
    8;                    // corners
    -0.5; -0.5; -0.5;,
     0.5; -0.5; -0.5;,
     0.5;  0.5; -0.5;,
    -0.5;  0.5; -0.5;,
    -0.5; -0.5;  0.5;,
     0.5; -0.5;  0.5;,
     0.5;  0.5;  0.5;,
    -0.5;  0.5;  0.5;;

    6;                    // faces, four corners each
    4; 0, 3, 2, 1;,       // -z
    4; 4, 5, 6, 7;,       // +z
    4; 0, 1, 5, 4;,       // -y
    4; 3, 7, 6, 2;,       // +y
    4; 0, 4, 7, 3;,       // -x
    4; 1, 2, 6, 5;;       // +x

    MeshNormals {
      6;                  // one normal per face, so the faces stay flat
       0.0;  0.0; -1.0;,
       0.0;  0.0;  1.0;,
       0.0; -1.0;  0.0;,
       0.0;  1.0;  0.0;,
      -1.0;  0.0;  0.0;,
       1.0;  0.0;  0.0;;
      6;                  // which normal each face's corners use
      4; 0, 0, 0, 0;,
      4; 1, 1, 1, 1;,
      4; 2, 2, 2, 2;,
      4; 3, 3, 3, 3;,
      4; 4, 4, 4, 4;,
      4; 5, 5, 5, 5;;
    }
  }
}
