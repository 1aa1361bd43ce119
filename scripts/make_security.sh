#!/usr/bin/env bash
# DDS Security keystore of the c2g service (docs/service.md, "Running it on a network"), made with openssl the
# way SROS2's keystore tooling does it:
#
#   scripts/make_security.sh OUT server:NAME client:NAME ...   # creates the CAs on first use, then the identities
#   scripts/make_security.sh OUT observer:NAME                 # may only read c2g/v*/status, c2g/hello (monitoring)
#   scripts/make_security.sh OUT revoke:NAME                   # revokes NAME's certificate (identity CRL)
#
# OUT/ca/ holds the private keys of the two CAs (keep it off the machines that run c2g); every OUT/NAME/ is one
# identity, usable as `--security OUT/NAME` (or C2G_SECURITY_DIR):
#   identity_ca.pem     the CA that signs every participant's certificate (authentication, builtin.PKI-DH)
#   permissions_ca.pem  the CA that signs governance and permissions documents (builtin.Access-Permissions)
#   cert.pem, key.pem   this participant's certificate (subject CN=NAME) and its private key (ECDSA P-256)
#   governance.p7s      the domain's rules, S/MIME-signed: authenticated discovery, encrypted discovery,
#                       liveliness and payloads, read and write access control on c2g/*
#   permissions.p7s     what NAME may do, S/MIME-signed: a client publishes c2g/v*/request and subscribes to
#                       c2g/v*/reply, c2g/v*/status and c2g/hello (every protocol version, docs/contract.md); a
#                       server the reverse; an observer only subscribes to c2g/v*/status and c2g/hello;
#                       everything else is denied
#   identity_crl.pem    the identity CA's revocation list (present once something was revoked)
# Run again on the same OUT, it adds identities under the same CAs; an existing NAME is an error (revoke it, or
# delete OUT/NAME, to re-issue). Environment: C2G_CERT_DAYS (identity certificates and permissions, default 730),
# C2G_CA_DAYS (CAs, default 3650), C2G_DOMAINS ("MIN-MAX" domain ids the documents cover, default 0-232).
set -euo pipefail

usage() {
  echo "usage: $0 OUT (server:NAME | client:NAME | observer:NAME | revoke:NAME)..." >&2
  echo "  NAME: letters, digits, '.', '_' and '-'" >&2
  exit 2
}
[ $# -ge 2 ] || usage
command -v openssl > /dev/null || { echo "$0: openssl is not installed (apt-get install openssl)" >&2; exit 1; }

OUT=$1
shift
CERT_DAYS=${C2G_CERT_DAYS:-730}
CA_DAYS=${C2G_CA_DAYS:-3650}
DOMAINS=${C2G_DOMAINS:-0-232}
DOMAIN_MIN=${DOMAINS%-*}
DOMAIN_MAX=${DOMAINS#*-}
[[ $DOMAIN_MIN =~ ^[0-9]+$ && $DOMAIN_MAX =~ ^[0-9]+$ ]] || { echo "$0: C2G_DOMAINS must be MIN-MAX" >&2; exit 2; }

# Check every argument before touching OUT.
for arg in "$@"; do
  role=${arg%%:*}
  name=${arg#*:}
  [[ $arg == *:* && ($role == server || $role == client || $role == observer || $role == revoke) ]] || usage
  [[ $name =~ ^[A-Za-z0-9._-]+$ && $name != ca && $name != . && $name != .. ]] || {
    echo "$0: bad identity name '$name' (letters, digits, '.', '_', '-'; not 'ca')" >&2
    exit 2
  }
done

mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
CA=$OUT/ca
umask 077

# openssl prints progress on stderr; keep it for errors only.
run_openssl() {
  local log
  if ! log=$(openssl "$@" 2>&1); then
    echo "$0: openssl $1 failed:" >&2
    echo "$log" >&2
    exit 1
  fi
}

# ISO 8601 in UTC, as the permissions document wants it.
utc_in_days() { date -u -d "@$(($(date +%s) + $1 * 86400))" +%Y-%m-%dT%H:%M:%S; }

sign_smime() {  # IN OUT: signed by the permissions CA, text/plain, detached (what Fast DDS verifies)
  run_openssl smime -sign -text -in "$1" -out "$2" -signer "$CA/permissions_ca.pem" -inkey "$CA/permissions_ca.key"
}

make_ca() {
  mkdir -p "$CA/issued"
  : > "$CA/index.txt"
  echo 1000 > "$CA/serial"
  echo 1000 > "$CA/crlnumber"
  cat > "$CA/openssl.cnf" << EOF
# openssl ca configuration of the identity CA (made by scripts/make_security.sh).
[ ca ]
default_ca = identity_ca

[ identity_ca ]
dir = $CA
database = \$dir/index.txt
new_certs_dir = \$dir/issued
certificate = \$dir/identity_ca.pem
private_key = \$dir/identity_ca.key
serial = \$dir/serial
crlnumber = \$dir/crlnumber
default_md = sha256
default_days = $CERT_DAYS
default_crl_days = $CA_DAYS
unique_subject = no
policy = policy_cn
x509_extensions = identity_cert
crl_extensions = crl_ext

[ policy_cn ]
commonName = supplied

[ identity_cert ]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid

[ crl_ext ]
authorityKeyIdentifier = keyid

[ req ]
distinguished_name = req_dn
prompt = no

[ req_dn ]
CN = unused

[ ca_cert ]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
EOF
  local which
  for which in identity permissions; do
    run_openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$CA/${which}_ca.key"
    run_openssl req -config "$CA/openssl.cnf" -x509 -new -key "$CA/${which}_ca.key" -sha256 -days "$CA_DAYS" \
      -subj "/CN=c2g ${which} CA" -extensions ca_cert -out "$CA/${which}_ca.pem"
  done

  # One governance document for the domain. Unauthenticated participants are not admitted; discovery,
  # liveliness and the c2g topics' payloads are encrypted; every c2g/* endpoint needs a permission.
  cat > "$CA/governance.xml" << EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>c2g/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign_smime "$CA/governance.xml" "$CA/governance.p7s"
}

# <topics> block for a list of topic names.
topics_xml() {
  local t
  echo "          <topics>"
  for t in "$@"; do echo "            <topic>$t</topic>"; done
  echo "          </topics>"
  # Requests routed to one server travel in partition c2g.server.<id>; "*" also matches the default partition.
  echo "          <partitions><partition>*</partition></partitions>"
}

make_identity() {  # ROLE NAME
  local role=$1 name=$2 dir=$OUT/$2
  if [ -e "$dir" ]; then
    echo "$0: $dir exists: revoke:$name and delete it to issue a new identity under that name" >&2
    exit 1
  fi
  local tmp
  tmp=$(mktemp -d "$OUT/.new-$name.XXXXXX")
  run_openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$tmp/key.pem"
  run_openssl req -config "$CA/openssl.cnf" -new -key "$tmp/key.pem" -subj "/CN=$name" -out "$tmp/cert.csr"
  # Valid from a day ago: a peer whose clock is a little behind still accepts it.
  run_openssl ca -batch -config "$CA/openssl.cnf" -notext -startdate "$(date -u -d '1 day ago' +%Y%m%d%H%M%SZ)" \
    -in "$tmp/cert.csr" -out "$tmp/cert.pem"
  rm -f "$tmp/cert.csr"

  local pub sub
  case $role in
    client)
      pub=('c2g/v*/request')
      sub=('c2g/v*/reply' 'c2g/v*/status' c2g/hello)
      ;;
    server)
      pub=('c2g/v*/reply' 'c2g/v*/status' c2g/hello)
      sub=('c2g/v*/request')
      ;;
    observer)
      pub=()
      sub=('c2g/v*/status' c2g/hello)
      ;;
  esac
  {
    cat << EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="c2g_${role}_$name">
      <subject_name>CN=$name</subject_name>
      <validity>
        <not_before>$(utc_in_days -1)</not_before>
        <not_after>$(utc_in_days "$CERT_DAYS")</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range></domains>
EOF
    if [ ${#pub[@]} -gt 0 ]; then
      echo "        <publish>"
      topics_xml "${pub[@]}"
      echo "        </publish>"
    fi
    echo "        <subscribe>"
    topics_xml "${sub[@]}"
    cat << EOF
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } > "$tmp/permissions.xml"
  sign_smime "$tmp/permissions.xml" "$tmp/permissions.p7s"
  cp "$CA/identity_ca.pem" "$CA/permissions_ca.pem" "$CA/governance.p7s" "$tmp/"
  [ -f "$CA/identity_crl.pem" ] && cp "$CA/identity_crl.pem" "$tmp/"
  echo "$role" > "$tmp/role"
  chmod 600 "$tmp/key.pem"
  chmod 644 "$tmp"/*.pem "$tmp"/*.p7s "$tmp/permissions.xml" "$tmp/role"
  chmod 700 "$tmp"
  mv "$tmp" "$dir"
  echo "$dir ($role, CN=$name)"
}

revoke_identity() {  # NAME: adds its certificate to the identity CRL and copies the CRL into every identity
  local name=$1 cert=$OUT/$1/cert.pem
  [ -f "$cert" ] || { echo "$0: no identity $name under $OUT" >&2; exit 1; }
  run_openssl ca -config "$CA/openssl.cnf" -revoke "$cert"
  run_openssl ca -config "$CA/openssl.cnf" -gencrl -out "$CA/identity_crl.pem"
  local d
  for d in "$OUT"/*/; do
    [ "$d" = "$CA/" ] || [ ! -f "$d/cert.pem" ] || install -m 644 "$CA/identity_crl.pem" "$d/identity_crl.pem"
  done
  echo "revoked $name: copy identity_crl.pem to every deployed identity folder and restart those participants"
}

if [ ! -f "$CA/permissions_ca.pem" ]; then
  [ -z "$(ls -A "$OUT")" ] || { echo "$0: $OUT is not empty and has no ca/: not a c2g keystore" >&2; exit 1; }
  make_ca
  echo "$CA (identity and permissions CAs, governance; keep its keys private)"
fi

for arg in "$@"; do
  role=${arg%%:*}
  name=${arg#*:}
  if [ "$role" = revoke ]; then
    revoke_identity "$name"
  else
    make_identity "$role" "$name"
  fi
done
