variable kink string -25.754
variable kink1 string -25.754
variable nkink1 string 7
variable reach1 string 5.225
