linear_extrude() square();
