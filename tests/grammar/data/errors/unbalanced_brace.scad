cube();
}}
