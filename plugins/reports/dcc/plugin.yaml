format: triaxcal-plugin/1
id: dcc
kind: report
version: 1.0.0
abi: "5.0"
library: triaxcal_dcc
description: "certificate.dcc.xml: PTB Digital Calibration Certificate 3.1.2 (D-SI 2.1.0), validated against its schema before it is written (docs/reports.md)"
parameters:
  lab:
    type: string
    default: ""
    description: the lab file (triaxcal-lab/1); a relative path is relative to the procedure's directory ("" = the bench's lab:, which the host sets; triaxcal report --lab)
  traceability:
    type: string
    default: ""
    description: the run's traceability record (inputs/traceability.json, triaxcal-traceability/1), set by the host at the run and by triaxcal report DIR; "" = the lab file's reference_standards of the bench (docs/reports.md)
  customer:
    type: string
    default: ""
    description: id of the customer in the lab file's customers ("" = its default_customer)
  certificate_number:
    type: string
    default: ""
    description: the certificate's unique identifier ("" = <prefix>-<dut id>-<UTC start of the run>)
  performance_location:
    type: string
    choices: [laboratory, customer, laboratoryBranch, customerBranch, other]
    default: laboratory
    description: where the calibration was performed
  dut_manufacturer:
    type: string
    default: ""
    description: manufacturer of the DUT ("" = written as "not stated")
  dut_model:
    type: string
    default: ""
    description: model of the DUT ("" = not written)
  dut_serial:
    type: string
    default: ""
    description: the manufacturer's serial number of the DUT ("" = not written)
  schema_dir:
    type: string
    default: ""
    description: directory with dcc.xsd and SI_Format.xsd of DCC 3.1.2 ("" = the one fixed at build time, TRIAXCAL_DCC_SCHEMA_DIR)
