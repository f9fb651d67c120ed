# Install/unInstall package files in LAMMPS
# mode = 0/1/2 for uninstall/install/update

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    cp $1 ..
    if (test $mode = 2) then
      echo "  updating src/$1"
    fi
  fi
}

# all package files with no dependencies (the /omp variants are in OPENMP)

for file in *.cpp *.h; do
  test -f ${file} && action $file
done

# the Eigen3 headers: EIGEN3_INCLUDE_DIR if set, else pkg-config, else Debian's place

eigen_include () {
  if (test -n "$EIGEN3_INCLUDE_DIR") then
    echo "$EIGEN3_INCLUDE_DIR"
  elif (pkg-config --exists eigen3 2> /dev/null) then
    pkg-config --cflags-only-I eigen3 | sed -e 's/^ *-I//' -e 's/ *$//'
  else
    echo /usr/include/eigen3
  fi
}

# edit the 2 Makefile.package files: csph_SYSINC holds the Eigen3 path, so that the
# settings line and the PKG_SYSINC entry can be found and removed again

if (test $mode = 1) then

  eigen=`eigen_include`
  if (test ! -e "$eigen/Eigen/Dense") then
    echo "CSPH needs the Eigen3 headers: $eigen/Eigen/Dense not found, set EIGEN3_INCLUDE_DIR"
  fi

  if (test -e ../Makefile.package) then
    sed -i -e 's/[^ \t]*csph[^ \t]* //g' ../Makefile.package
    sed -i -e 's|^PKG_SYSINC =[ \t]*|&$(csph_SYSINC) |' ../Makefile.package
  fi

  if (test -e ../Makefile.package.settings) then
    sed -i -e '/^csph_SYSINC =/d' ../Makefile.package.settings
    echo "csph_SYSINC = -I$eigen" >> ../Makefile.package.settings
  fi

elif (test $mode = 0) then

  if (test -e ../Makefile.package) then
    sed -i -e 's/[^ \t]*csph[^ \t]* //g' ../Makefile.package
  fi

  if (test -e ../Makefile.package.settings) then
    sed -i -e '/^csph_SYSINC =/d' ../Makefile.package.settings
  fi

fi
