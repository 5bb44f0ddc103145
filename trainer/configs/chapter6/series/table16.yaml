# Thesis Table 16: the 14 skill sets of Table 13 under each default-action series,
# composite fitness. 70 experiments of 10 trials x 500 generations x 500 rule sets at thesis scale.
name: table16
rows:
  - label: HA1
    experiments: [../ha1/exp01.yaml, ../ha1/exp02.yaml, ../ha1/exp03.yaml, ../ha1/exp04.yaml, ../ha1/exp05.yaml, ../ha1/exp06.yaml, ../ha1/exp07.yaml, ../ha1/exp08.yaml, ../ha1/exp09.yaml, ../ha1/exp10.yaml, ../ha1/exp11.yaml, ../ha1/exp12.yaml, ../ha1/exp13.yaml, ../ha1/exp14.yaml]
  - label: HA2
    experiments: [../ha2/exp01.yaml, ../ha2/exp02.yaml, ../ha2/exp03.yaml, ../ha2/exp04.yaml, ../ha2/exp05.yaml, ../ha2/exp06.yaml, ../ha2/exp07.yaml, ../ha2/exp08.yaml, ../ha2/exp09.yaml, ../ha2/exp10.yaml, ../ha2/exp11.yaml, ../ha2/exp12.yaml, ../ha2/exp13.yaml, ../ha2/exp14.yaml]
  - label: HA3
    experiments: [../ha3/exp01.yaml, ../ha3/exp02.yaml, ../ha3/exp03.yaml, ../ha3/exp04.yaml, ../ha3/exp05.yaml, ../ha3/exp06.yaml, ../ha3/exp07.yaml, ../ha3/exp08.yaml, ../ha3/exp09.yaml, ../ha3/exp10.yaml, ../ha3/exp11.yaml, ../ha3/exp12.yaml, ../ha3/exp13.yaml, ../ha3/exp14.yaml]
  - label: None, Hunt consequent allowed
    experiments: [../none-hunt/exp01.yaml, ../none-hunt/exp02.yaml, ../none-hunt/exp03.yaml, ../none-hunt/exp04.yaml, ../none-hunt/exp05.yaml, ../none-hunt/exp06.yaml, ../none-hunt/exp07.yaml, ../none-hunt/exp08.yaml, ../none-hunt/exp09.yaml, ../none-hunt/exp10.yaml, ../none-hunt/exp11.yaml, ../none-hunt/exp12.yaml, ../none-hunt/exp13.yaml, ../none-hunt/exp14.yaml]
  - label: None, no Hunt consequent
    experiments: [../none/exp01.yaml, ../none/exp02.yaml, ../none/exp03.yaml, ../none/exp04.yaml, ../none/exp05.yaml, ../none/exp06.yaml, ../none/exp07.yaml, ../none/exp08.yaml, ../none/exp09.yaml, ../none/exp10.yaml, ../none/exp11.yaml, ../none/exp12.yaml, ../none/exp13.yaml, ../none/exp14.yaml]
