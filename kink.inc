variable kink string none
