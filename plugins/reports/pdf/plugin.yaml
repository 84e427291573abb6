format: triaxcal-plugin/1
id: pdf
kind: report
version: 1.0.0
abi: "5.0"
library: triaxcal_pdf
description: "certificate.pdf: a calibration certificate with the content of ISO/IEC 17025 7.8 (results with U and k rounded per GUM 7.2.6), drawn with Cairo and Pango; none for a run that did not complete (docs/reports.md)"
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
    description: the certificate's unique number ("" = <prefix>-<dut id>-<UTC start of the run>, as the dcc report's)
  performance_location:
    type: string
    choices: [laboratory, customer, laboratoryBranch, customerBranch, other]
    default: laboratory
    description: where the calibration was performed
  dut_manufacturer:
    type: string
    default: ""
    description: manufacturer of the DUT ("" = stated as "not stated")
  dut_model:
    type: string
    default: ""
    description: model of the DUT ("" = not stated)
  dut_serial:
    type: string
    default: ""
    description: the manufacturer's serial number of the DUT ("" = not stated)
  item_condition:
    type: string
    default: ""
    description: condition of the item at receipt ("" = not stated)
  date_of_receipt:
    type: string
    default: ""
    description: date the item was received, yyyy-mm-dd ("" = not stated)
  issue_date:
    type: string
    default: ""
    description: date of issue, yyyy-mm-dd ("" = the UTC date the certificate is written)
