# idl: topic types, generated with idlc_generate. (filled in by the component work)
