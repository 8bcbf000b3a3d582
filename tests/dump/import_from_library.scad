use <lib/importer.scad>
import_tetra();
