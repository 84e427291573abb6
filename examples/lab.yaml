# A fictitious calibration laboratory, for the dcc report's certificates (docs/reports.md).
# Every name, address, number and person here is invented.
format: triaxcal-lab/1
laboratory:
  name: Example Vibration Calibration Laboratory
  code: EVCL-0042
  email: calibration@vibration-lab.example
  phone: "+49 531 000000"
  address:
    street: Teststrasse
    street_no: "12"
    post_code: "38100"
    city: Braunschweig
    country_code: DE
responsible_persons:
  - {name: Dr. Erika Beispiel, role: Head of the laboratory, main_signer: true}
  - {name: Max Muster, role: Calibration engineer}
customers:
  acme:
    name: ACME Sensors GmbH
    email: quality@acme-sensors.example
    address: {street: Industrieweg, street_no: "7", post_code: "30159", city: Hannover, country_code: DE}
  inhouse:
    name: Example Vibration Calibration Laboratory, reference equipment
    email: calibration@vibration-lab.example
    address: {city: Braunschweig, country_code: DE}
default_customer: acme
certificate_prefix: EVCL
# Optional: the reference standards of the lab's benches, for the certificates' traceability
# statement of a run whose bench file names no reference instrument (a bench file that does is
# the statement's source: docs/bench-format.md); `benches`: the bench ids a standard serves;
# without it, every bench.
reference_standards:
  - name: Laser Doppler vibrometer (reference velocity)
    identification: LDV-0001
    certificate: PTB-1.71-2026-0815
    calibrated_by: Physikalisch-Technische Bundesanstalt (PTB), traceable to the SI
    calibration_date: "2026-03-02"
    due_date: "2028-03-01"
    benches: [sim-lf-bench, benchsim-lf-bench, benchsim-lf-bench-generator, benchsim-lf-bench-analog]
  - name: Digitizer, 24 bit (voltage and sampling time base)
    identification: DAQ-0007
    certificate: EVCL-E-2026-1120
    calibrated_by: Example Vibration Calibration Laboratory, electrical section (DAkkS D-K-00000-01-00)
    calibration_date: "2026-11-20"
    due_date: "2028-11-19"
    benches: [sim-lf-bench, benchsim-lf-bench, benchsim-lf-bench-generator, benchsim-lf-bench-analog]
  - name: Inclinometer (clamp angles)
    identification: INC-0003
    certificate: EVCL-G-2025-0931
    calibrated_by: Example Vibration Calibration Laboratory, geometry section
    calibration_date: "2025-11-14"
    due_date: "2027-11-13"
