#!/usr/bin/env bash
# Makes a TEST public-key infrastructure for DDS Security (docs/security.md): an identity CA and
# a permissions CA (self-signed, EC prime256v1), one certificate + key per participant name,
# and governance and permissions documents signed by the permissions CA (S/MIME, openssl smime).
# Not for production: the CA keys are unencrypted and sit next to the certificates.
#
# Usage: scripts/make-security.sh OUTDIR [NAME ...]      (default names: gyrocompass topside)
# Writes into OUTDIR:
#   identity_ca.pem, permissions_ca.pem (+ *_key.pem)   the two CAs
#   NAME_cert.pem, NAME_key.pem                          a participant identity (subject CN=NAME)
#   governance.xml/.p7s, permissions.xml/.p7s            the documents and their signed forms
#   NAME.yaml                                            the security.* keys of gyrocompass's config
# Cyclone 0.10.2 refuses domain ids above 230 in these documents (its DDS Security limit).
# Governance: domains 0-230, no unauthenticated participants, join access control, discovery
# and liveliness protected (ENCRYPT), every topic's data ENCRYPTed with read/write access control.
# Permissions: each NAME may publish and subscribe every topic on domains 0-230, valid 2024-2044.
set -euo pipefail

if [ $# -lt 1 ]; then
  echo "usage: $0 OUTDIR [NAME ...]" >&2
  exit 2
fi
out=$1
shift
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(gyrocompass topside)
command -v openssl >/dev/null || { echo "make-security: openssl not found (scripts/setup.sh)" >&2; exit 1; }
for n in "${names[@]}"; do
  [[ $n =~ ^[A-Za-z0-9_.-]+$ ]] || { echo "make-security: bad name '$n', allowed [A-Za-z0-9_.-]" >&2; exit 2; }
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
[[ $out != *,* ]] || { echo "make-security: OUTDIR must not contain ',' (CYCLONEDDS_URI splits at commas)" >&2; exit 2; }
cd "$out"

days=7300
quiet() { "$@" >/dev/null 2>&1 || { echo "make-security: failed: $*" >&2; "$@"; exit 1; }; }

make_ca() {  # $1 = file stem, $2 = CN
  quiet openssl ecparam -name prime256v1 -genkey -noout -out "$1_key.pem"
  quiet openssl req -x509 -new -key "$1_key.pem" -sha256 -days "$days" -subj "/CN=$2" -out "$1.pem"
}
make_ca identity_ca "gyrocompass test identity CA"
make_ca permissions_ca "gyrocompass test permissions CA"

for n in "${names[@]}"; do
  quiet openssl ecparam -name prime256v1 -genkey -noout -out "${n}_key.pem"
  quiet openssl req -new -key "${n}_key.pem" -sha256 -subj "/CN=${n}" -out "${n}.csr"
  quiet openssl x509 -req -in "${n}.csr" -CA identity_ca.pem -CAkey identity_ca_key.pem \
    -CAcreateserial -sha256 -days "$days" -out "${n}_cert.pem"
  rm -f "${n}.csr"
done

cat > governance.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds>
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML

{
  cat <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds>
  <permissions>
XML
  for n in "${names[@]}"; do
    cat <<XML
    <grant name="${n}_grant">
      <subject_name>CN=${n}</subject_name>
      <validity><not_before>2024-01-01T00:00:00</not_before><not_after>2044-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></publish>
        <subscribe><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
XML
  done
  cat <<'XML'
  </permissions>
</dds>
XML
} > permissions.xml

for doc in governance permissions; do
  quiet openssl smime -sign -in "$doc.xml" -text -out "$doc.p7s" \
    -signer permissions_ca.pem -inkey permissions_ca_key.pem
done

for n in "${names[@]}"; do
  cat > "$n.yaml" <<YAML
# DDS Security for participant "$n" (made by scripts/make-security.sh; a TEST PKI)
security:
  enabled: true
  identity_ca: "$out/identity_ca.pem"
  identity_certificate: "$out/${n}_cert.pem"
  private_key: "$out/${n}_key.pem"
  permissions_ca: "$out/permissions_ca.pem"
  governance: "$out/governance.p7s"
  permissions: "$out/permissions.p7s"
YAML
done
echo "make-security: wrote $out (${names[*]})"
